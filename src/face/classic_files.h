#pragma once
// The classic Parke-Waters face files (Parke & Waters, Computer Facial Animation, 1996), which
// the thesis's face was built from:
//   faceline.dat  a count, then x y z of each node of the left half of the face (x <= 0);
//   index.dat     a count, then four 1-based node numbers per polygon; a first number of 1000
//                 marks a triangle of the other three, and a quad p1 p2 p3 p4 is split into
//                 (p1 p2 p3) and (p1 p3 p4);
//   muscle.dat    a count, then per muscle a name, the insertion into the skin (x y z), the
//                 attachment to bone (x y z), then fall start, fall finish, zone in degrees and
//                 clamp.
// index.dat's polygons are clockwise seen from outside; they are turned counter-clockwise on
// load. The right half is the mirror image (x -> -x, triangle order reversed); nodes on the midline
// (x = 0) are shared by both halves so the face stays one connected surface.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "face/muscle.h"

namespace yuz {

struct ClassicFace {
    // The left-half nodes in file order, then the mirror image of every node off the midline,
    // in file order: skin.attr files for a classic face follow this order.
    std::vector<glm::vec3> positions;
    std::vector<glm::uvec3> triangles;
    std::size_t left_node_count = 0;
    std::size_t file_entry_count = 0;  // polygons listed in index.dat
};

ClassicFace load_classic_face(const std::filesystem::path& faceline,
                              const std::filesystem::path& index);

// Muscles of muscle.dat, each given `formula` and the tag `tags[name]` (BOTH if absent).
std::vector<Muscle> load_classic_muscles(const std::filesystem::path& muscle_file,
                                         MuscleFormula formula,
                                         const std::map<std::string, ActionTag>& tags = {});

}  // namespace yuz
