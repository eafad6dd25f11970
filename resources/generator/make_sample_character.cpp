// rigscope-make-sample: writes RigScope's bundled sample character.
//
//   rigscope-make-sample OUTPUT.glb [--obj REST_POSE.obj]
//
// The character is built in four steps, one file each: skeleton.cpp (joints and names), body_mesh.cpp
// (the skin and its weights), clips.cpp (Walk, Idle, Wave baked at 30 fps) and glb_writer.cpp (the
// glTF model). Nothing is random and nothing depends on the clock: the same build writes the same bytes.
// --obj also writes the rest-pose mesh as Wavefront OBJ, to eyeball proportions in any viewer.

#include "body_mesh.h"
#include "clips.h"
#include "glb_writer.h"
#include "skeleton.h"

#include <cstdio>
#include <cstring>
#include <string>

namespace {

bool writeObj(const sample::BodyMesh& mesh, const std::string& path)
{
    std::FILE* f = std::fopen(path.c_str(), "w");
    if (!f)
        return false;
    for (const glm::vec3& p : mesh.positions)
        std::fprintf(f, "v %.5f %.5f %.5f\n", p.x, p.y, p.z);
    for (const glm::vec3& n : mesh.normals)
        std::fprintf(f, "vn %.4f %.4f %.4f\n", n.x, n.y, n.z);
    for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3)
        std::fprintf(f, "f %u//%u %u//%u %u//%u\n", mesh.indices[i] + 1, mesh.indices[i] + 1, mesh.indices[i + 1] + 1,
                     mesh.indices[i + 1] + 1, mesh.indices[i + 2] + 1, mesh.indices[i + 2] + 1);
    return std::fclose(f) == 0;
}

int usage()
{
    std::fprintf(stderr, "usage: rigscope-make-sample OUTPUT.glb [--obj REST_POSE.obj]\n");
    return 2;
}

} // namespace

int main(int argc, char** argv)
{
    std::string output;
    std::string obj;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--obj") == 0 && i + 1 < argc)
            obj = argv[++i];
        else if (argv[i][0] != '-' && output.empty())
            output = argv[i];
        else
            return usage();
    }
    if (output.empty())
        return usage();

    const sample::Skeleton skeleton = sample::buildSkeleton();
    const sample::BodyMesh mesh = sample::buildBodyMesh(skeleton);
    const std::vector<sample::ClipData> clips = sample::buildClips(skeleton);

    std::string error;
    if (!sample::writeSampleGlb(skeleton, mesh, clips, output, error)) {
        std::fprintf(stderr, "rigscope-make-sample: %s\n", error.c_str());
        return 1;
    }
    if (!obj.empty() && !writeObj(mesh, obj)) {
        std::fprintf(stderr, "rigscope-make-sample: cannot write %s\n", obj.c_str());
        return 1;
    }

    std::printf("%s: %zu vertices, %zu triangles, %zu joints\n", output.c_str(), mesh.positions.size(),
                mesh.indices.size() / 3, skeleton.joints.size());
    for (const sample::ClipData& clip : clips) {
        std::size_t keys = 0;
        for (const sample::Track& track : clip.tracks)
            keys += track.times.size();
        std::printf("  clip %s: %zu channels, %zu keys\n", clip.name.c_str(), clip.tracks.size(), keys);
    }
    return 0;
}
