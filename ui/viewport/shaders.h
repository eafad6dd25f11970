#pragma once
// GLSL 3.30 core sources of the viewport's two programs (they run on Mesa llvmpipe too).
//
// Mesh: attributes 0 position, 1 normal, 2 tint in [0, 1] (the selected joint's skin weight); uniforms
// uModel / uNormalMatrix (identity for skinned meshes, already in world space), uViewProjection, uEye, uBaseColor,
// uTintColor, uLightDirection, uFlatNormals (derive normals from screen-space derivatives when the mesh has none).
// Lambert key light + hemisphere ambient, lit from both sides (rigs often have open or flipped geometry). Lines:
// attributes 0 position, 1 colour; uniforms uViewProjection, uPointSize.

namespace rigscope::ui::shaders {

extern const char* const kMeshVertex;
extern const char* const kMeshFragment;
extern const char* const kLineVertex;
extern const char* const kLineFragment;

} // namespace rigscope::ui::shaders
