#include "ui/viewport/shaders.h"

namespace rigscope::ui::shaders {

const char* const kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aNormal;
layout(location = 2) in float aTint;
uniform mat4 uViewProjection;
uniform mat4 uModel;
uniform mat3 uNormalMatrix;
out vec3 vWorld;
out vec3 vNormal;
out float vTint;
void main()
{
    vec4 world = uModel * vec4(aPosition, 1.0);
    vWorld = world.xyz;
    vNormal = uNormalMatrix * aNormal;
    vTint = aTint;
    gl_Position = uViewProjection * world;
}
)";

const char* const kMeshFragment = R"(#version 330 core
in vec3 vWorld;
in vec3 vNormal;
in float vTint;
uniform vec3 uEye;
uniform vec3 uBaseColor;
uniform vec3 uTintColor;
uniform vec3 uLightDirection;
uniform bool uFlatNormals;
out vec4 fragColor;
void main()
{
    vec3 n = uFlatNormals ? cross(dFdx(vWorld), dFdy(vWorld)) : vNormal;
    n = length(n) > 0.0 ? normalize(n) : vec3(0.0, 1.0, 0.0);
    if (dot(n, uEye - vWorld) < 0.0)
        n = -n;
    vec3 base = mix(uBaseColor, uTintColor, clamp(vTint, 0.0, 1.0));
    vec3 ambient = mix(vec3(0.20, 0.18, 0.16), vec3(0.42, 0.47, 0.55), 0.5 + 0.5 * n.y);
    float key = max(dot(n, normalize(uLightDirection)), 0.0);
    vec3 linear = base * (ambient + vec3(0.85) * key);
    fragColor = vec4(pow(linear, vec3(1.0 / 2.2)), 1.0);
}
)";

const char* const kLineVertex = R"(#version 330 core
layout(location = 0) in vec3 aPosition;
layout(location = 1) in vec3 aColor;
uniform mat4 uViewProjection;
uniform float uPointSize;
out vec3 vColor;
void main()
{
    vColor = aColor;
    gl_Position = uViewProjection * vec4(aPosition, 1.0);
    gl_PointSize = uPointSize;
}
)";

const char* const kLineFragment = R"(#version 330 core
in vec3 vColor;
out vec4 fragColor;
void main()
{
    fragColor = vec4(vColor, 1.0);
}
)";

} // namespace rigscope::ui::shaders
