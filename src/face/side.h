#pragma once
// Which side of the face a part belongs to.

#include <cstdint>

namespace yuz {

enum class Side : std::uint8_t { Left, Right };  // the face's own left is +x

}  // namespace yuz
