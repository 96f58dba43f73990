#include "image/deflate_runs.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>

namespace image {
namespace {

static_assert(std::endian::native == std::endian::little, "bytes are read and written as words");

constexpr size_t kBlockBytes = 65535;  // input per block: at most one stored block's worth
constexpr int kLitLenSymbols = 286;
constexpr int kEndOfBlock = 256;
// Runs shorter than 4 are left as literals: on rendered pictures they cost more bits as a
// length code than as literals, and finding them costs more time than they save.
constexpr int kMinRun = 4, kMaxRun = 258;

// RFC 1951 3.2.5: lengths 3..258 as symbol 257 + code and extra bits.
constexpr uint16_t kLengthBase[29] = {3,  4,  5,  6,  7,  8,  9,  10, 11,  13,  15,  17,  19,  23, 27,
                                      31, 35, 43, 51, 59, 67, 83, 99, 115, 131, 163, 195, 227, 258};
constexpr uint8_t kLengthExtraBits[29] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                          2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};

struct LengthCode {
  uint16_t symbol;
  uint8_t extraBits;
  uint8_t extraValue;
};

const std::array<LengthCode, kMaxRun + 1>& lengthCodes() {
  static const std::array<LengthCode, kMaxRun + 1> table = [] {
    std::array<LengthCode, kMaxRun + 1> t{};
    for (int code = 0; code < 28; ++code)
      for (int length = kLengthBase[code]; length < kLengthBase[code + 1]; ++length)
        t[length] = {uint16_t(257 + code), kLengthExtraBits[code], uint8_t(length - kLengthBase[code])};
    t[258] = {285, 0, 0};  // 258 has its own symbol (284 with extra 31 is not allowed)
    return t;
  }();
  return table;
}

// Huffman code lengths for freq[0, n), none longer than `limit`; unused symbols get 0. The
// code is always complete: a lone used symbol is given a partner of length 1. When the
// optimal code is too deep, frequencies are halved until it is not (all equal gives
// ceil(log2 n), within every limit deflate has).
void huffmanLengths(const uint32_t* freq, int n, int limit, uint8_t* lengths) {
  std::vector<uint32_t> f(freq, freq + n);
  std::vector<int> symbols;
  for (int s = 0; s < n; ++s)
    if (f[s]) symbols.push_back(s);
  std::fill(lengths, lengths + n, 0);
  if (symbols.size() < 2) {
    int used = symbols.empty() ? 0 : symbols[0];
    lengths[used] = 1;
    lengths[used == 0 ? 1 : 0] = 1;
    return;
  }
  const int m = int(symbols.size());
  std::vector<uint64_t> weight(2 * m);
  std::vector<int> parent(2 * m), depth(2 * m);
  for (;;) {
    std::stable_sort(symbols.begin(), symbols.end(), [&](int a, int b) { return f[a] < f[b]; });
    for (int k = 0; k < m; ++k) weight[k] = f[symbols[k]];
    // Two queues: leaves in order of weight, and merged nodes, made in order of weight.
    int leaf = 0, node = m;
    auto lightest = [&](int next) { return leaf < m && (node >= next || weight[leaf] <= weight[node]) ? leaf++ : node++; };
    for (int next = m; next < 2 * m - 1; ++next) {
      int a = lightest(next), b = lightest(next);
      weight[next] = weight[a] + weight[b];
      parent[a] = parent[b] = next;
    }
    depth[2 * m - 2] = 0;
    int deepest = 0;
    for (int k = 2 * m - 3; k >= 0; --k) {
      depth[k] = depth[parent[k]] + 1;
      if (k < m) deepest = std::max(deepest, depth[k]);
    }
    if (deepest <= limit) {
      for (int k = 0; k < m; ++k) lengths[symbols[k]] = uint8_t(depth[k]);
      return;
    }
    for (int s : symbols) f[s] = (f[s] + 1) / 2;
  }
}

// Canonical codes (RFC 1951 3.2.2), bit-reversed because deflate sends codes from their
// first bit while the bit writer fills from the least significant end.
void canonicalCodes(const uint8_t* lengths, int n, uint16_t* codes) {
  int count[16] = {}, next[16] = {};
  for (int s = 0; s < n; ++s) count[lengths[s]]++;
  count[0] = 0;
  for (int bits = 1, code = 0; bits < 16; ++bits) next[bits] = code = (code + count[bits - 1]) << 1;
  for (int s = 0; s < n; ++s) {
    if (!lengths[s]) continue;
    unsigned code = unsigned(next[lengths[s]]++), reversed = 0;
    for (int b = 0; b < lengths[s]; ++b) reversed |= ((code >> b) & 1u) << (lengths[s] - 1 - b);
    codes[s] = uint16_t(reversed);
  }
}

// Bits go out from the least significant end, as deflate packs them. The bits so far are
// written 8 bytes at a time (the buffer must have 8 bytes to spare past its end), and only
// whole bytes count as written.
class BitWriter {
 public:
  explicit BitWriter(uint8_t* at) : at_(at) {}
  // bits <= 32, value < 2^bits.
  void put(uint32_t value, unsigned bits) {
    buffer_ |= uint64_t(value) << count_;
    count_ += bits;
    std::memcpy(at_, &buffer_, 8);  // little-endian: x86-64 and ARM64 are
    at_ += count_ >> 3;
    buffer_ >>= count_ & ~7u;
    count_ &= 7;
  }
  // Pads to a byte boundary.
  void align() {
    if (count_) put(0, 8 - count_);
    buffer_ = 0;
  }
  void bytes(const uint8_t* data, size_t size) {  // after align()
    std::memcpy(at_, data, size);
    at_ += size;
  }
  uint8_t* at() const { return at_; }

 private:
  uint8_t* at_;
  uint64_t buffer_ = 0;
  unsigned count_ = 0;
};

void storedBlock(BitWriter& bits, const uint8_t* data, size_t size, bool final) {
  bits.put(final ? 1 : 0, 3);  // BFINAL, BTYPE 00
  bits.align();
  const uint8_t header[4] = {uint8_t(size), uint8_t(size >> 8), uint8_t(~size), uint8_t(~size >> 8)};
  bits.bytes(header, 4);
  if (size) bits.bytes(data, size);
}

// The code lengths of both alphabets, run-length coded with symbols 16, 17 and 18 (3.2.7).
struct LengthSymbol {
  uint8_t symbol, extraBits, extraValue;
};

std::vector<LengthSymbol> runLengthCoded(const uint8_t* lengths, int n) {
  std::vector<LengthSymbol> out;
  for (int i = 0; i < n;) {
    const uint8_t v = lengths[i];
    int run = 1;
    while (i + run < n && lengths[i + run] == v) ++run;
    i += run;
    if (v == 0) {
      for (; run >= 11; run -= std::min(run, 138)) out.push_back({18, 7, uint8_t(std::min(run, 138) - 11)});
      if (run >= 3) out.push_back({17, 3, uint8_t(run - 3)}), run = 0;
    } else {
      out.push_back({v, 0, 0});
      for (--run; run >= 3; run -= std::min(run, 6)) out.push_back({16, 2, uint8_t(std::min(run, 6) - 3)});
    }
    for (; run > 0; --run) out.push_back({v, 0, 0});
  }
  return out;
}

// How many of at[0, longest) equal b, knowing that the first kMinRun do; 8 bytes at a time.
size_t runLength(const uint8_t* at, size_t longest, uint8_t b) {
  const uint64_t all = 0x0101010101010101ull * b;
  size_t run = kMinRun;
  for (; run + 8 <= longest; run += 8) {
    uint64_t word;
    std::memcpy(&word, at + run, 8);
    if (uint64_t differ = word ^ all) return run + size_t(__builtin_ctzll(differ) / 8);
  }
  while (run < longest && at[run] == b) ++run;
  return run;
}

// Where the next run starts in data[i, end): the first k >= max(i, 1) with data[k - 1] equal
// to each of data[k, k + kMinRun) (the run copies the byte before it), or end. Five places a
// step: a word of each byte XOR the one before is zero where the two are equal.
size_t nextRun(const uint8_t* data, size_t i, size_t end) {
  static_assert(kMinRun == 4, "the word test below looks for 4 equal neighbours");
  constexpr uint64_t kLow7 = 0x7F7F7F7F7F7F7F7Full, kFirstFive = 0x0000008080808080ull;
  i = std::max<size_t>(i, 1);
  for (; i + 8 <= end; i += 5) {
    uint64_t before, here;
    std::memcpy(&before, data + i - 1, 8);
    std::memcpy(&here, data + i, 8);
    const uint64_t x = before ^ here;
    const uint64_t equal = ~(((x & kLow7) + kLow7) | x | kLow7);  // 0x80 in each zero byte
    if (uint64_t starts = equal & (equal >> 8) & (equal >> 16) & (equal >> 24) & kFirstFive)
      return i + size_t(__builtin_ctzll(starts) / 8);
  }
  for (; i + kMinRun <= end; ++i)
    if (data[i - 1] == data[i] && data[i] == data[i + 1] && data[i + 1] == data[i + 2] &&
        data[i + 2] == data[i + 3])
      return i;
  return end;
}

// Adds the bytes p[0, n) to the literal counts, in four tables: a run of one byte value
// would otherwise wait on its own counter's last increment.
void countLiterals(const uint8_t* p, size_t n, uint32_t (&counts)[4][256]) {
  size_t i = 0;
  for (; i + 4 <= n; i += 4) {
    counts[0][p[i]]++;
    counts[1][p[i + 1]]++;
    counts[2][p[i + 2]]++;
    counts[3][p[i + 3]]++;
  }
  for (; i < n; ++i) counts[0][p[i]]++;
}

struct Run {
  size_t at, length;
};

// One block: the bytes data[begin, end) as literals and runs (a run may copy data[begin - 1]).
void block(const uint8_t* data, size_t begin, size_t end, bool final, BitWriter& bits,
           std::vector<Run>& runs) {
  const auto& lengthCode = lengthCodes();
  uint32_t freq[kLitLenSymbols] = {};
  uint32_t literals[4][256] = {};
  runs.clear();
  for (size_t i = begin; i < end;) {
    const size_t at = nextRun(data, i, end);
    countLiterals(data + i, at - i, literals);
    if (at == end) break;
    const size_t run = runLength(data + at, std::min<size_t>(kMaxRun, end - at), data[at]);
    runs.push_back({at, run});
    freq[lengthCode[run].symbol]++;
    i = at + run;
  }
  for (int b = 0; b < 256; ++b) freq[b] = literals[0][b] + literals[1][b] + literals[2][b] + literals[3][b];
  freq[kEndOfBlock] = 1;

  uint8_t lengths[kLitLenSymbols + 2];
  huffmanLengths(freq, kLitLenSymbols, 15, lengths);
  int literalCount = kLitLenSymbols;
  while (literalCount > 257 && lengths[literalCount - 1] == 0) --literalCount;
  // Distances: only distance 1 (code 0) is used; codes 0 and 1 of one bit keep it complete.
  lengths[literalCount] = lengths[literalCount + 1] = 1;
  std::vector<LengthSymbol> header = runLengthCoded(lengths, literalCount + 2);
  uint32_t headerFreq[19] = {};
  for (const LengthSymbol& s : header) headerFreq[s.symbol]++;
  uint8_t headerLengths[19];
  huffmanLengths(headerFreq, 19, 7, headerLengths);
  static constexpr uint8_t kOrder[19] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1, 15};
  int orderCount = 19;
  while (orderCount > 4 && headerLengths[kOrder[orderCount - 1]] == 0) --orderCount;

  // The block's exact size, to fall back to a stored block when coding would not pay.
  uint64_t size = 3 + 5 + 5 + 4 + 3 * orderCount;
  for (const LengthSymbol& s : header) size += headerLengths[s.symbol] + s.extraBits;
  for (int s = 0; s < kLitLenSymbols; ++s) size += uint64_t(freq[s]) * lengths[s];
  for (int s = 257; s < kLitLenSymbols; ++s)
    size += uint64_t(freq[s]) * (kLengthExtraBits[s - 257] + 1);  // extra bits, distance code
  if (size >= 8 * (end - begin) + 40) {
    storedBlock(bits, data + begin, end - begin, final);
    return;
  }

  uint16_t codes[kLitLenSymbols] = {};
  canonicalCodes(lengths, literalCount, codes);  // the distance codes are 0 and 1
  uint16_t headerCodes[19] = {};
  canonicalCodes(headerLengths, 19, headerCodes);
  bits.put(final ? 1 : 0, 1);
  bits.put(2, 2);  // dynamic Huffman codes
  bits.put(uint32_t(literalCount - 257), 5);
  bits.put(2 - 1, 5);
  bits.put(uint32_t(orderCount - 4), 4);
  for (int k = 0; k < orderCount; ++k) bits.put(headerLengths[kOrder[k]], 3);
  for (const LengthSymbol& s : header) {
    bits.put(headerCodes[s.symbol], headerLengths[s.symbol]);
    if (s.extraBits) bits.put(s.extraValue, s.extraBits);
  }
  // A run is its length code, its extra bits and the one-bit distance code 0, in one put.
  uint32_t runCode[kMaxRun + 1] = {}, runBits[kMaxRun + 1] = {};
  if (!runs.empty())
    for (int run = kMinRun; run <= kMaxRun; ++run) {
      const LengthCode& c = lengthCode[run];
      runCode[run] = codes[c.symbol] | uint32_t(c.extraValue) << lengths[c.symbol];
      runBits[run] = lengths[c.symbol] + c.extraBits + 1;
    }
  uint32_t literal[256];  // code | length << 16
  for (int b = 0; b < 256; ++b) literal[b] = codes[b] | uint32_t(lengths[b]) << 16;
  BitWriter out = bits;  // a local copy stays in registers
  auto putLiterals = [&](const uint8_t* p, size_t n) {
    size_t i = 0;
    for (; i + 2 <= n; i += 2) {  // two literals (at most 30 bits) in one put
      const uint32_t first = literal[p[i]], second = literal[p[i + 1]];
      out.put((first & 0xFFFF) | (second & 0xFFFF) << (first >> 16), (first >> 16) + (second >> 16));
    }
    if (i < n) out.put(literal[p[i]] & 0xFFFF, literal[p[i]] >> 16);
  };
  size_t i = begin;
  for (const Run& run : runs) {
    putLiterals(data + i, run.at - i);
    out.put(runCode[run.length], runBits[run.length]);
    i = run.at + run.length;
  }
  putLiterals(data + i, end - i);
  bits = out;
  bits.put(codes[kEndOfBlock], lengths[kEndOfBlock]);
}

}  // namespace

void deflateRuns(const uint8_t* data, size_t size, bool last, std::vector<uint8_t>& out) {
  const size_t blocks = (size + kBlockBytes - 1) / kBlockBytes;
  // A block takes at most 42 bits over its data: a dynamic one is kept only when shorter
  // than 8 * length + 40 bits, and a stored one is 3 header bits, up to 7 of padding and 32 of
  // lengths. The end adds an empty stored block and a partial byte, and the bit writer needs
  // 8 bytes of slack.
  const size_t start = out.size();
  out.resize(start + size + 6 * blocks + 24);
  BitWriter bits(out.data() + start);
  std::vector<Run> runs;
  for (size_t begin = 0; begin < size; begin += kBlockBytes) {
    const size_t end = std::min(size, begin + kBlockBytes);
    block(data, begin, end, last && end == size, bits, runs);
  }
  if (!last)
    storedBlock(bits, nullptr, 0, false);  // the sync flush: byte-aligned, not final
  else if (size == 0)
    storedBlock(bits, nullptr, 0, true);
  bits.align();
  out.resize(size_t(bits.at() - out.data()));
}

}  // namespace image
