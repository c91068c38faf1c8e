#pragma once
// A rendered frame as the renderer hands it to the image writers: scene-linear beauty, data
// AOVs and Cryptomatte ranks, all full float, row-major from the top-left pixel. The renderer
// fills it; the image module names channels, converts colour, and writes files.

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace yuz {

// One AOV layer, e.g. {"albedo", {"R","G","B"}}, {"N", {"X","Y","Z"}}, {"Z", {"Z"}},
// {"diffuse_skin", {"R","G","B"}}. Colour layers are in the working space; data layers
// (normals, positions, depth) are never graded nor lossily compressed.
struct AovLayer {
    std::string name;
    std::vector<std::string> channels;
    bool is_data = false;
    std::vector<float> pixels;  // width * height * channels.size(), interleaved
};

// Cryptomatte (1.1): per pixel, the `ranks` IDs with the largest coverage, most first.
// IDs are MurmurHash3 of the names in `names` (see core/hash.h); an empty rank has coverage 0.
struct CryptomatteLayer {
    std::string name;                  // "CryptoObject" or "CryptoMaterial"
    std::vector<std::string> names;    // every name that can appear (for the manifest)
    int ranks = 6;
    std::vector<std::uint32_t> ids;    // width * height * ranks
    std::vector<float> coverage;       // width * height * ranks
};

struct FrameBuffer {
    int width = 0, height = 0;
    int frame = 0;
    std::vector<float> beauty;         // width * height * 4: R G B A, scene-linear, premultiplied
    std::vector<AovLayer> aovs;
    std::vector<CryptomatteLayer> cryptomattes;
    // Facts for metadata: spp, render time, camera matrices, ... as strings or numbers
    // that the image writer copies into the file header.
    std::map<std::string, std::string> string_attributes;
    std::map<std::string, double> number_attributes;
    std::vector<float> world_to_camera;  // 16 floats, row-major (empty if unknown)
    std::vector<float> world_to_ndc;     // 16 floats, row-major (empty if unknown)
    std::uint64_t bad_samples = 0;       // NaN/Inf samples dropped (counted, never written)
};

}  // namespace yuz
