// The data the pair kernels read and write (fixdec_kernels.hpp): a tile's member lanes, the
// filtered survivors of one side of a tile pair, and the duo boxes built from them.
#pragma once

#include "core/broadphase/details/fixdec_constants.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace fixdec::broadphase_backends::fixdec_details {

// One tile's member slots as structure of arrays (a view into TileLayout): local coordinates in
// units of r and grid coordinates; `count` members, padded to a multiple of 4 with lanes that fail
// every float test.
struct TileLanes {
    const float* x = nullptr;
    const float* y = nullptr;
    const float* z = nullptr;
    const float* gi = nullptr;
    const float* gj = nullptr;
    std::uint32_t slot = 0;  // the first member's slot
    std::uint32_t count = 0;
};

// Filtered members of one side of a tile pair, local coordinates relative to the first tile,
// kept in duos: both members of a tile duo (slots 2q, 2q + 1) when either survives, the other
// one marked dead in `live`.
struct Survivors {
    std::vector<float> x, y, z, gi, gj;
    std::vector<std::uint32_t> slot;
    std::vector<std::uint8_t> live;  // per group of four entries: the surviving ones (bit mask)
    std::uint32_t n = 0;

    void reserve(std::size_t cap)
    {
        for (auto* v : {&x, &y, &z, &gi, &gj})
            if (v->size() < cap) v->resize(cap);
        if (slot.size() < cap) slot.resize(cap);
        if (live.size() < cap / 4) live.resize(cap / 4);
    }
    // Both members of a duo (n is even between duo pushes); `alive`: bit 0 the first, bit 1 the
    // second.
    void push_duo(const float* px, const float* py, const float* pz, const float* pgi, const float* pgj,
                  std::uint32_t pslot, unsigned alive)
    {
        const auto bits = static_cast<std::uint8_t>(alive << (n % 4));
        live[n / 4] = n % 4 == 0 ? bits : static_cast<std::uint8_t>(live[n / 4] | bits);
        for (std::uint32_t l = 0; l < 2; ++l) {
            x[n + l] = px[l];
            y[n + l] = py[l];
            z[n + l] = pz[l];
            gi[n + l] = pgi[l];
            gj[n + l] = pgj[l];
            slot[n + l] = pslot + l;
        }
        n += 2;
    }
    // Pads to a multiple of 4 with lanes that fail every distance test.
    void pad()
    {
        for (std::uint32_t k = n; k % 4 != 0; ++k) {
            live[k / 4] &= static_cast<std::uint8_t>(~(1u << (k % 4)));
            x[k] = y[k] = z[k] = kFar;
            gi[k] = gj[k] = -kFar;
            slot[k] = 0;
        }
    }
};

// Boxes of the duos (consecutive pairs) of a survivor list, inflated by the reach, structure of
// arrays.
struct DuoBoxes {
    std::array<std::vector<float>, 3> lo, hi, c;  // box, and the centre of the bounding sphere
    std::vector<float> reach_sq;                  // (sphere radius + reach)^2, rounded up
    void reserve(std::size_t duos)
    {
        for (int k = 0; k < 3; ++k) {
            if (lo[k].size() < duos) lo[k].resize(duos);
            if (hi[k].size() < duos) hi[k].resize(duos);
            if (c[k].size() < duos) c[k].resize(duos);
        }
        if (reach_sq.size() < duos) reach_sq.resize(duos);
    }
};

// A tile's own duo boxes (members 2q and 2q + 1), kDuoFields arrays of `stride` entries: lo x,
// y, z, then hi x, y, z; padding duos are empty boxes, which admit nothing.
struct TileDuos {
    const float* boxes = nullptr;
    std::uint32_t stride = 0;
};

}  // namespace fixdec::broadphase_backends::fixdec_details
