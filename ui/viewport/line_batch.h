#pragma once
// Coloured line and point geometry for the overlays (grid, skeleton, bounds), as interleaved
// position.xyz + colour.rgb floats ready for one glBufferData. Reused frame after frame: clear() keeps the
// capacity.

#include "core/bounds/aabb.h"

#include <glm/glm.hpp>

#include <vector>

namespace rigscope::ui {

class LineBatch {
public:
    static constexpr int kFloatsPerVertex = 6;

    void clear() { m_data.clear(); }
    bool empty() const { return m_data.empty(); }
    int vertexCount() const { return static_cast<int>(m_data.size() / kFloatsPerVertex); }
    const std::vector<float>& data() const { return m_data; }

    void addVertex(const glm::vec3& position, const glm::vec3& color);
    void addLine(const glm::vec3& a, const glm::vec3& b, const glm::vec3& color);
    // The 12 edges of the box (nothing for an empty box).
    void addBox(const Aabb& box, const glm::vec3& color);
    // Three great circles (one per axis plane), `segments` lines each.
    void addSphere(const glm::vec3& center, float radius, const glm::vec3& color, int segments = 64);
    // A square grid on the plane y = height, centred on (cx, cz), `cells` per side; every fifth line brighter.
    void addGrid(float cx, float cz, float height, float cellSize, int cells, const glm::vec3& color,
                 const glm::vec3& majorColor);

private:
    std::vector<float> m_data;
};

} // namespace rigscope::ui
