// Where the external test data (../shared/data) lives. FIXDEC_DATA_DIR overrides it. Tests that
// need it call FIXDEC_REQUIRE_DATA(), which skips with the reason when it is absent; .ci/run fails
// when any test skipped, so CI can never pass without having checked the external answers.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fixdec::test {

inline std::filesystem::path data_dir()
{
    if (const char* env = std::getenv("FIXDEC_DATA_DIR"); env && *env)
        return env;
    return FIXDEC_DEFAULT_DATA_DIR;
}

inline std::filesystem::path source_dir() { return FIXDEC_SOURCE_DIR; }
inline std::filesystem::path fixdec_binary() { return FIXDEC_BINARY; }

} // namespace fixdec::test

#define FIXDEC_REQUIRE_DATA()                                                                    \
    do {                                                                                         \
        if (!std::filesystem::exists(::fixdec::test::data_dir() / "README.txt"))                 \
            GTEST_SKIP() << "external test data not found at " << ::fixdec::test::data_dir()     \
                         << " (set FIXDEC_DATA_DIR to the shared/data folder)";                   \
    } while (0)
