#include "core/profile/vrm_version_change.h"

#include <tiny_gltf.h>

#include "core/io/extension_holders.h"

#include <algorithm>
#include <set>

namespace rigscope {

namespace {

using Value = tinygltf::Value;

bool isVrm1Extension(const std::string& name)
{
    return name.rfind("VRMC_", 0) == 0;
}

void eraseName(std::vector<std::string>& names, const std::string& name)
{
    names.erase(std::remove(names.begin(), names.end(), name), names.end());
}

// Removes the VRM 1.0 extensions of one object, remembering which were there.
void dropVrm1Extensions(tinygltf::ExtensionMap& extensions, std::set<std::string>& dropped)
{
    for (auto it = extensions.begin(); it != extensions.end();) {
        if (isVrm1Extension(it->first)) {
            dropped.insert(it->first);
            it = extensions.erase(it);
        } else {
            ++it;
        }
    }
}

std::string notCarried(const char* from, const char* to, const std::string& what)
{
    return std::string("VRM ") + from + " to " + to + ": not carried over: " + what;
}

void dropVrm0(tinygltf::Model& model, std::vector<std::string>& findings)
{
    const auto it = model.extensions.find("VRM");
    if (it == model.extensions.end())
        return;
    const Value& block = it->second;
    const auto has = [&](const char* key) { return block.IsObject() && block.Has(key); };
    for (const auto& [key, what] : {std::pair{"blendShapeMaster", "expressions (VRM.blendShapeMaster)"},
                                    std::pair{"firstPerson", "first person and look-at (VRM.firstPerson)"},
                                    std::pair{"secondaryAnimation", "spring bones (VRM.secondaryAnimation)"},
                                    std::pair{"materialProperties", "MToon materials (VRM.materialProperties)"}})
        if (has(key))
            findings.push_back(notCarried("0.x", "1.0", what));
    if (has("humanoid") && block.Get("humanoid").IsObject()) {
        // The 0.x humanoid's muscle settings and per-bone limits have no VRM 1.0 field.
        const Value& humanoid = block.Get("humanoid");
        bool settings = humanoid.Keys().size() > 1 || !humanoid.Has("humanBones");
        const Value& bones = humanoid.Get("humanBones");
        for (std::size_t i = 0; bones.IsArray() && i < bones.ArrayLen() && !settings; ++i)
            for (const std::string& key : bones.Get(int(i)).Keys())
                settings = settings || (key != "bone" && key != "node" && key != "useDefaultValues");
        if (settings)
            findings.push_back(notCarried("0.x", "1.0", "the humanoid's bone settings (VRM.humanoid)"));
    }
    model.extensions.erase(it);
    findings.push_back("VRM 0.x extension 'VRM' dropped: the copy holds one VRM version (VRMC_vrm)");
}

void dropVrm1(tinygltf::Model& model, std::vector<std::string>& findings)
{
    if (const auto it = model.extensions.find("VRMC_vrm"); it != model.extensions.end() && it->second.IsObject()) {
        for (const auto& [key, what] : {std::pair{"expressions", "expressions (VRMC_vrm.expressions)"},
                                        std::pair{"firstPerson", "first person (VRMC_vrm.firstPerson)"},
                                        std::pair{"lookAt", "look-at (VRMC_vrm.lookAt)"}})
            if (it->second.Has(key))
                findings.push_back(notCarried("1.0", "0.x", what));
    }
    std::set<std::string> dropped;
    io::forEachExtensionHolder(model, [&](auto& object) { dropVrm1Extensions(object.extensions, dropped); });
    for (const std::string& name : model.extensionsUsed)
        if (isVrm1Extension(name))
            dropped.insert(name);
    for (const std::string& name : dropped) {
        eraseName(model.extensionsUsed, name);
        eraseName(model.extensionsRequired, name);
        if (name == "VRMC_vrm")
            continue;
        const std::string what = name == "VRMC_springBone"        ? "spring bones (VRMC_springBone)"
                                 : name == "VRMC_materials_mtoon" ? "MToon materials (VRMC_materials_mtoon)"
                                 : name == "VRMC_node_constraint" ? "node constraints (VRMC_node_constraint)"
                                                                  : name;
        findings.push_back(notCarried("1.0", "0.x", what));
    }
    if (dropped.count("VRMC_vrm"))
        findings.push_back("VRM 1.0 extension 'VRMC_vrm' dropped: the copy holds one VRM version (VRM)");
}

} // namespace

void dropOtherVrmVersion(tinygltf::Model& model, VrmVersion version, std::vector<std::string>& findings)
{
    if (version == VrmVersion::V1) {
        dropVrm0(model, findings);
        eraseName(model.extensionsUsed, "VRM");
        eraseName(model.extensionsRequired, "VRM");
    } else {
        dropVrm1(model, findings);
    }
}

} // namespace rigscope
