// yuz: renders a talking synthetic face from tagged Turkish text.

#include <fmt/core.h>

#include <cstdio>

#include "app/command.h"
#include "core/error.h"

int main(int argc, char** argv) {
    CLI::App app{"yuz: renders a talking synthetic face from tagged Turkish text", "yuz"};
    app.set_version_flag("--version", "yuz " YUZ_VERSION);
    app.require_subcommand(1);
    app.fallthrough(false);

    yuz::app::CommandSlot slot;
    // One line per subcommand (see command.h).
    yuz::app::add_pose_command(app, slot);
    yuz::app::add_bench_command(app, slot);
    yuz::app::add_timeline_command(app, slot);
    yuz::app::add_check_command(app, slot);
    yuz::app::add_render_command(app, slot);
    yuz::app::add_farm_command(app, slot);

    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        app.exit(e);
        return 2;
    }
    if (!slot.run) return 2;
    try {
        return slot.run();
    } catch (const yuz::UsageError& e) {
        fmt::print(stderr, "yuz: {}\n", e.what());
        return 2;
    } catch (const yuz::InputError& e) {
        fmt::print(stderr, "{}\n", e.what());
        return 1;
    } catch (const std::exception& e) {
        fmt::print(stderr, "yuz: error: {}\n", e.what());
        return 1;
    }
}
