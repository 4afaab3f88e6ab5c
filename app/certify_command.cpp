// PLACEHOLDER: replaced by the real 'certify' command.
#include "app/commands.hpp"

namespace fixdec::app {
void register_certify(CLI::App& root, CommandAction& action)
{
    auto* cmd = root.add_subcommand("certify", "(not built yet)");
    cmd->callback([&action] { action = [] { return 3; }; });
}
} // namespace fixdec::app
