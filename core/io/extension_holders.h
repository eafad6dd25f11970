#pragma once
// Internal to core: every object of a tinygltf model that carries `extras` and `extensions`, for the passes that
// treat them all alike (core/io/empty_values.h, core/profile/vrm_version_change.h). Include <tiny_gltf.h> first.

namespace rigscope::io {

// Calls visit(object) on the model itself, its asset, and every accessor, animation (and its channels and
// samplers), buffer, bufferView, material (and its PBR block and texture infos), mesh (and its primitives), node,
// texture, image, skin, sampler, camera, scene and light. `Model` is tinygltf::Model, const or not.
template <typename Model, typename Visit> void forEachExtensionHolder(Model& model, const Visit& visit)
{
    visit(model);
    visit(model.asset);
    for (auto& accessor : model.accessors)
        visit(accessor);
    for (auto& animation : model.animations) {
        visit(animation);
        for (auto& channel : animation.channels)
            visit(channel);
        for (auto& sampler : animation.samplers)
            visit(sampler);
    }
    for (auto& buffer : model.buffers)
        visit(buffer);
    for (auto& view : model.bufferViews)
        visit(view);
    for (auto& material : model.materials) {
        visit(material);
        visit(material.pbrMetallicRoughness);
        visit(material.pbrMetallicRoughness.baseColorTexture);
        visit(material.pbrMetallicRoughness.metallicRoughnessTexture);
        visit(material.normalTexture);
        visit(material.occlusionTexture);
        visit(material.emissiveTexture);
    }
    for (auto& mesh : model.meshes) {
        visit(mesh);
        for (auto& primitive : mesh.primitives)
            visit(primitive);
    }
    for (auto& node : model.nodes)
        visit(node);
    for (auto& texture : model.textures)
        visit(texture);
    for (auto& image : model.images)
        visit(image);
    for (auto& skin : model.skins)
        visit(skin);
    for (auto& sampler : model.samplers)
        visit(sampler);
    for (auto& camera : model.cameras)
        visit(camera);
    for (auto& scene : model.scenes)
        visit(scene);
    for (auto& light : model.lights)
        visit(light);
}

} // namespace rigscope::io
