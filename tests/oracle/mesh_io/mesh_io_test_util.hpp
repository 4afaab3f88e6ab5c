// Helpers for the mesh reader tests: parse a string and capture the InputError message.
#pragma once

#include "oracle/mesh_io/mesh.hpp"

#include <gtest/gtest.h>

#include <string>

namespace fixdec::oracle::test {

// The message of the InputError thrown by parsing `content`, or "" when it parsed.
inline std::string parse_error(const std::string& content, const std::string& name, MeshFormat format)
{
    try {
        parse_mesh(content, name, format);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

inline bool starts_with(const std::string& s, const std::string& prefix) { return s.rfind(prefix, 0) == 0; }

}  // namespace fixdec::oracle::test

// The parse fails with a message that starts with `prefix` ("name:line:col:").
#define EXPECT_PARSE_ERROR(content, name, format, prefix)                                                              \
    do {                                                                                                               \
        const std::string msg_ = ::fixdec::oracle::test::parse_error(content, name, format);                           \
        EXPECT_TRUE(::fixdec::oracle::test::starts_with(msg_, prefix))                                                 \
            << "expected an error starting with '" << (prefix) << "', got '" << msg_ << "'";                           \
    } while (0)
