#pragma once
// A one-line progress bar on stderr, drawn only when enabled (stderr is a terminal).
#include <cstdio>

namespace fixdec::app {

class ProgressBar {
public:
    ProgressBar(bool enabled, int total) : m_enabled(enabled), m_total(total > 0 ? total : 1) {}
    void update(int done)
    {
        if (!m_enabled) return;
        const int width = 40;
        const int filled = static_cast<int>(static_cast<long long>(done) * width / m_total);
        if (filled == m_last && done != m_total) return;
        m_last = filled;
        std::fprintf(stderr, "\r[");
        for (int k = 0; k < width; ++k) std::fputc(k < filled ? '#' : '.', stderr);
        std::fprintf(stderr, "] %d/%d", done, m_total);
        std::fflush(stderr);
    }
    void finish()
    {
        if (m_enabled) std::fprintf(stderr, "\n");
    }

private:
    bool m_enabled;
    int m_total;
    int m_last = -1;
};

}  // namespace fixdec::app
