#pragma once
// Frame ranges as users and farm managers write them: "12", "1-48", "1-10,20-30".

#include <string_view>
#include <vector>

namespace yuz {

// The frames named by `spec`, in increasing order without repeats, each within [first, last]
// (the clip's frames). Throws UsageError naming the part that is wrong.
std::vector<int> parse_frame_ranges(std::string_view spec, int first, int last);

}  // namespace yuz
