// Where the public test data lives: tests/data/ in the project (byte-for-byte copies of upstream
// files, their licences and a README of sources and answers beside them), so a fresh clone runs
// every test with nothing beside it. FIXDEC_DATA_DIR overrides it. Tests that need it call
// FIXDEC_REQUIRE_DATA(), which FAILS (never skips) when the data is not there.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace fixdec::test {

inline std::filesystem::path data_dir()
{
    if (const char* env = std::getenv("FIXDEC_DATA_DIR"); env && *env) return env;
    return FIXDEC_DEFAULT_DATA_DIR;
}

inline std::filesystem::path source_dir() { return FIXDEC_SOURCE_DIR; }
inline std::filesystem::path fixdec_binary() { return FIXDEC_BINARY; }

}  // namespace fixdec::test

#define FIXDEC_REQUIRE_DATA()                                                                                          \
    do {                                                                                                               \
        if (!std::filesystem::exists(::fixdec::test::data_dir() / "README.txt"))                                       \
            GTEST_FAIL() << "test data not found at " << ::fixdec::test::data_dir()                                    \
                         << " (it ships in tests/data; FIXDEC_DATA_DIR overrides the folder)";                         \
    } while (0)
