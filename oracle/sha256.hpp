// SHA-256 (FIPS 180-4) of a byte string, as 64 lowercase hex digits: certificates name each
// frame's file by its content.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>

namespace fixdec::oracle {

class Sha256 {
public:
    Sha256();
    void update(std::string_view bytes);
    // The digest of everything given so far; the object must not be updated afterwards.
    std::array<std::uint8_t, 32> finish();

private:
    void block(const std::uint8_t* p);
    std::array<std::uint32_t, 8> m_h;
    std::array<std::uint8_t, 64> m_buffer{};
    std::size_t m_buffered = 0;
    std::uint64_t m_length = 0;  // bytes
};

std::string sha256_hex(std::string_view bytes);

}  // namespace fixdec::oracle
