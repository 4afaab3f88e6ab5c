#include "app/commands.hpp"

#include <string>

namespace fixdec::app {
namespace {
std::string g_invocation;

std::string shell_quote(const std::string& s)
{
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                          "0123456789-_./=:,+") == std::string::npos)
        return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}
} // namespace

const std::string& invocation() { return g_invocation; }

void set_invocation(int argc, char** argv)
{
    g_invocation.clear();
    for (int a = 0; a < argc; ++a) {
        if (a) g_invocation += ' ';
        g_invocation += shell_quote(a == 0 ? std::string("fixdec") : std::string(argv[a]));
    }
}

} // namespace fixdec::app
