#pragma once
// The VRM meta of a written VRM, and the licence question every writer of a VRM's copy asks first.
//
// VRM 1.0's meta (`VRMC_vrm.meta`) and VRM 0.x's (`VRM.meta`) name the model, its authors and its licence.
// A VRM written over the same version keeps the file's meta as it was, field for field, and changes only what
// the caller gives (VrmMeta); written as the other version, the fields that correspond are converted and the
// rest is listed in a finding; without a meta in the file the documented defaults apply, each with a finding.
// Field by field in core/profile/FORMATS.md.

#include "core/common/result.h"
#include "core/io/gltf_document.h"

#include <optional>
#include <string>
#include <vector>

namespace tinygltf {
class Value;
}

namespace rigscope {

enum class VrmVersion : std::uint8_t { V1, V0 };

struct VrmMeta {
    std::string name;       // empty: the file's meta name, else the model's file name without folders and extension
    std::string author;     // empty: the file's meta authors, else "unknown"
    std::string licenseUrl; // empty: the file's meta licence, else kVrmDefaultLicenseUrl
};
inline constexpr const char* kVrmDefaultLicenseUrl = "https://vrm.dev/licenses/1.0/";

// Whether the licence in `document`'s VRM meta lets a modified copy of the model be written. VRM 1.0 forbids it
// with meta.modification "prohibited", which is also the specification's default when the field is absent;
// VRM 0.x with a no-derivatives licenseName (CC_BY_ND, CC_BY_NC_ND). A file without a VRM meta states nothing.
// Forbidden and not `writeAnyway`: an Error naming the file, the meta field and the licence. Forbidden and
// `writeAnyway`: the finding that says so. Otherwise nullopt.
Result<std::optional<std::string>> checkVrmModificationLicence(const GltfDocument& document, bool writeAnyway);

// The meta object to write in `version`'s block of a copy of `document` (see the file comment). `defaultName`
// is the name used when neither `given` nor the file has one. Appends a finding for every field that took its
// default and for what the file's other-version meta held that `version` has no field for.
tinygltf::Value vrmMetaFor(const GltfDocument& document, VrmVersion version, const VrmMeta& given,
                           const std::string& defaultName, std::vector<std::string>& findings);

} // namespace rigscope
