#pragma once
// Shared by the libFuzzer targets: an empty folder for the input's "file" (external buffer URIs resolve
// inside it, so the fuzzer never reads the machine's files), and the read limits the targets use.

#include "core/io/gltf_document.h"

#include <cstdio>
#include <cstdlib>
#include <string>

namespace rigscope::fuzz {

// "<empty temporary folder>/input.<extension>"; the folder is created once per process.
std::string inputPath(const char* extension);

// Small limits: an input of a few kilobytes must not make the target allocate gigabytes, which libFuzzer
// would report as an out-of-memory crash although the limit is only a policy.
ReadOptions fuzzReadOptions();

// Prints the message and aborts: libFuzzer records the input as a crash.
[[noreturn]] inline void defect(const std::string& message)
{
    std::fprintf(stderr, "DEFECT: %s\n", message.c_str());
    std::abort();
}

} // namespace rigscope::fuzz
