#pragma once
// Mapping profiles as JSON files (the format is specified in core/profile/PROFILE_FORMAT.md).

#include "core/common/result.h"
#include "core/profile/mapping_profile.h"

#include <QByteArray>

#include <string>

namespace rigscope {

// Profiles larger than this are refused unread: a real profile is a few kilobytes per hundred bones.
inline constexpr qint64 kMaxMappingProfileBytes = 64ll << 20;

// The profile as UTF-8 JSON: fields in the documented order, 4-space indent, one line per bone. The profile must be
// valid (validateMappingProfile); that is asserted.
QByteArray serializeMappingProfile(const MappingProfile& profile);

// Parses and validates a profile. Errors carry `file` as given and a place: "offset N" for text that is
// not JSON, otherwise the JSON path of the offending value ("bones[3].type"), empty for the top level.
// Checked in this order: JSON syntax, top-level object, "format" tag, "version" (a newer version is refused
// with a message saying so, before any other field is looked at), then every field, then the rules of
// validateMappingProfile (duplicate names, duplicate types). Unknown extra fields are ignored.
Result<MappingProfile> parseMappingProfile(const QByteArray& json, const std::string& file = {});

// Reads and parses a profile file. An unreadable or oversized file is an Error naming it.
Result<MappingProfile> importMappingProfile(const std::string& path);

// Validates the profile and writes it with writeFileAtomically (core/output/atomic_write.h: the old file, if
// any, stays intact when writing fails; the error says the system's reason). Errors name `path`.
Result<void> exportMappingProfile(const MappingProfile& profile, const std::string& path);

} // namespace rigscope
