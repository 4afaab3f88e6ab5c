// PLACEHOLDER: replaced by the real 'queries' command.
#include "app/commands.hpp"

namespace fixdec::app {
void register_queries(CLI::App& root, CommandAction& action)
{
    auto* cmd = root.add_subcommand("queries", "(not built yet)");
    cmd->callback([&action] { action = [] { return 3; }; });
}
} // namespace fixdec::app
