#pragma once
// The default head as the renderer loads it (through the face module) and the shipped database,
// each loaded once per test binary: the checks that pose the head share them.

#include "database/database.h"
#include "face/head.h"

namespace yuz::test {

const Head& default_head();
const Database& default_database();

}  // namespace yuz::test
