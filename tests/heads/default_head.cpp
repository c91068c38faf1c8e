#include "heads/default_head.h"

#include <stdexcept>

#include "face/head_loader.h"
#include "heads/head_files.h"

namespace yuz::test {

const Head& default_head() {
    static const Head head = load_head(default_head_dir());
    return head;
}

const Database& default_database() {
    static const Database db = [] {
        Diagnostics diags;
        auto loaded = load_database(default_head_dir() / ".." / ".." / "database", diags);
        if (!loaded) throw std::runtime_error("the shipped database does not load");
        return *loaded;
    }();
    return db;
}

}  // namespace yuz::test
