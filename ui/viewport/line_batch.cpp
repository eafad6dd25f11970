#include "ui/viewport/line_batch.h"

#include <cmath>
#include <numbers>

namespace rigscope::ui {

void LineBatch::addVertex(const glm::vec3& position, const glm::vec3& color)
{
    m_data.insert(m_data.end(), {position.x, position.y, position.z, color.r, color.g, color.b});
}

void LineBatch::addLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color)
{
    addVertex(a, color);
    addVertex(b, color);
}

void LineBatch::addBox(const Aabb& box, const glm::vec3& color)
{
    if (box.isEmpty())
        return;
    const glm::vec3& lo = box.min;
    const glm::vec3& hi = box.max;
    auto corner = [&](int i) { return glm::vec3(i & 1 ? hi.x : lo.x, i & 2 ? hi.y : lo.y, i & 4 ? hi.z : lo.z); };
    // Corners differing in exactly one bit share an edge.
    for (int i = 0; i < 8; ++i)
        for (int bit = 1; bit < 8; bit <<= 1)
            if (!(i & bit))
                addLine(corner(i), corner(i | bit), color);
}

void LineBatch::addSphere(const glm::vec3& center, float radius, const glm::vec3& color, int segments)
{
    if (!(radius > 0.0f) || segments < 3)
        return;
    const float step = 2.0f * std::numbers::pi_v<float> / float(segments);
    for (int plane = 0; plane < 3; ++plane) {
        auto point = [&](int i) {
            const float c = std::cos(step * float(i)) * radius;
            const float s = std::sin(step * float(i)) * radius;
            switch (plane) {
            case 0: return center + glm::vec3(c, s, 0.0f);
            case 1: return center + glm::vec3(c, 0.0f, s);
            default: return center + glm::vec3(0.0f, c, s);
            }
        };
        for (int i = 0; i < segments; ++i)
            addLine(point(i), point(i + 1), color);
    }
}

void LineBatch::addGrid(float cx, float cz, float height, float cellSize, int cells, const glm::vec3& color,
                        const glm::vec3& majorColor)
{
    const float half = cellSize * float(cells);
    for (int i = -cells; i <= cells; ++i) {
        const glm::vec3& c = (i % 5 == 0) ? majorColor : color;
        const float offset = cellSize * float(i);
        addLine({cx + offset, height, cz - half}, {cx + offset, height, cz + half}, c);
        addLine({cx - half, height, cz + offset}, {cx + half, height, cz + offset}, c);
    }
}

} // namespace rigscope::ui
