#pragma once
// The database of 7.3: a mouth posture per visual class (letters.toml), the six expressions
// with lowest and highest definitions (expressions.toml), the SMILE and EYEBROW overlays
// likewise (overlays.toml; the other overlays are procedural), and the head's muscles in their
// canonical order (muscles.toml). The format is documented in data/database/README.md.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/error.h"
#include "database/pose.h"
#include "script/letters.h"
#include "script/tags.h"

namespace yuz {

struct Database {
    std::vector<std::string> muscles;                           // canonical order
    std::array<Pose, kVisualClassCount> letters;                // by VisualClass
    std::array<LevelDefinition, kExpressionCount> expressions;  // by Expression
    std::array<LevelDefinition, kLevelOverlayCount> overlays;   // by LevelOverlay

    const Pose& posture(VisualClass c) const { return letters[static_cast<int>(c)]; }
    const LevelDefinition& expression(Expression e) const {
        return expressions[static_cast<int>(e)];
    }
    const LevelDefinition& overlay(LevelOverlay o) const { return overlays[static_cast<int>(o)]; }
};

// The default database: data_dir()/database.
std::filesystem::path default_database_dir();

// Reads the four files of `dir`, reporting every problem in `diags`; empty if any is an error.
std::optional<Database> load_database(const std::filesystem::path& dir, Diagnostics& diags);

// muscles.toml alone (its `muscles` list).
std::optional<std::vector<std::string>> load_muscle_list(const std::filesystem::path& file,
                                                         Diagnostics& diags);

}  // namespace yuz
