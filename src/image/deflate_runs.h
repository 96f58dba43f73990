// A deflate encoder (RFC 1951) made for filtered picture rows, several times faster than
// zlib's fastest level: it looks for no matches but runs of one byte (a distance of 1, which
// is what the Up filter makes of flat areas and of rows equal to the one above), and codes
// everything else with a Huffman code built per block. On rendered pictures it compresses
// about as well as zlib's Z_RLE strategy.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

namespace image {

// Appends the deflate blocks for data[0, size) to `out`. With `last`, the final block is marked
// final and the stream ends. Without it, the blocks end with an empty stored block, byte-
// aligned (what zlib's sync flush writes), so that streams written for consecutive pieces of
// the data concatenate into one stream.
void deflateRuns(const uint8_t* data, size_t size, bool last, std::vector<uint8_t>& out);

}  // namespace image
