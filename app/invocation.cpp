#include "app/commands.hpp"
#include "app/replay.hpp"

#include <string>

namespace fixdec::app {
namespace {
std::string g_invocation;
}  // namespace

const std::string& invocation() { return g_invocation; }

void set_invocation(int argc, char** argv)
{
    g_invocation.clear();
    for (int a = 0; a < argc; ++a) {
        if (a) g_invocation += ' ';
        g_invocation += shell_quote(a == 0 ? std::string("fixdec") : std::string(argv[a]));
    }
}

}  // namespace fixdec::app
