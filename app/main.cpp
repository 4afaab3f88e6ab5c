// fixdec: the command-line front. Exit codes: 0 clean, 1 violations, 2 bad input or usage,
// 3 internal error.
#include "app/commands.hpp"
#include "core/types.hpp"

#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

int main(int argc, char** argv)
{
    using namespace fixdec;
    app::set_invocation(argc, argv);
    CLI::App root{"fixdec: a validation harness for cloth self-collision.\n"
                  "Simulates cloth with PCM/IM self-collision and the FixDeC cull, and checks\n"
                  "every frame with exact oracles (CGAL, FCL, libccd)."};
    root.set_version_flag("--version", std::string("fixdec ") + FIXDEC_VERSION, "Print the version and exit");
    root.require_subcommand(1);
    app::CommandAction action;
    app::register_run(root, action);
    app::register_certify(root, action);
    app::register_queries(root, action);
    app::register_fuzz(root, action);
    app::register_report(root, action);
    try {
        root.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return root.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return root.exit(e);
    } catch (const CLI::ParseError& e) {
        root.exit(e);
        return 2;
    }
    if (!action) {
        std::cerr << "fixdec: no command given (try --help)\n";
        return 2;
    }
    try {
        return action();
    } catch (const InputError& e) {
        std::cerr << "fixdec: error: " << e.what() << "\n";
        return 2;
    } catch (const std::exception& e) {
        std::cerr << "fixdec: internal error: " << e.what() << "\n";
        return 3;
    } catch (...) {
        std::cerr << "fixdec: internal error: unknown exception\n";
        return 3;
    }
}
