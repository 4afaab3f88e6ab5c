#include "app/replay.hpp"

#include "core/types.hpp"

#include <cstdlib>
#include <system_error>

namespace fixdec::app {

std::filesystem::path fixdec_executable()
{
    if (const char* env = std::getenv("FIXDEC"); env && *env) return std::filesystem::absolute(env);
    std::error_code ec;
    const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
    if (ec || self.empty())
        throw std::runtime_error("cannot resolve the running executable (/proc/self/exe); set FIXDEC");
    return self;
}

std::string shell_quote(const std::string& word)
{
    if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                "0123456789-_./=:,+") == std::string::npos)
        return word;
    std::string q(1, '\'');
    for (char c : word) {
        if (c == '\'')
            q.append("'\\''");
        else
            q.push_back(c);
    }
    q.push_back('\'');
    return q;
}

std::filesystem::path replay_dir(const std::filesystem::path& out_dir, int frame)
{
    return out_dir / ("replay-frame-" + std::to_string(frame));
}

std::string replay_line(const ReplayCommand& c, int frame)
{
    const auto binary = c.binary.empty() ? fixdec_executable() : std::filesystem::absolute(c.binary);
    std::string line = shell_quote(binary.string()) + " run " +
                       shell_quote(std::filesystem::absolute(c.scene).string()) + " --frames " + std::to_string(frame) +
                       " --out " + shell_quote(replay_dir(std::filesystem::absolute(c.out_dir), frame).string());
    for (const auto& [option, value] : c.options) {
        line.append(" ").append(option);
        if (!value.empty()) line.append(" ").append(shell_quote(value));
    }
    return line;
}

}  // namespace fixdec::app
