#include "app/diff_command.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "image/compare.h"
#include "image/png.h"

namespace {

constexpr int kWithin = 0, kBeyond = 1, kTrouble = 2;

int trouble(const std::string& message) {
  std::cerr << "vkx3d diff: error: " << message << "\n";
  return kTrouble;
}

bool number(std::string text, double& out) {
  // A share may be written as a percentage: 2% is 0.02.
  bool percent = !text.empty() && text.back() == '%';
  if (percent) text.pop_back();
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(out) || out < 0) return false;
  if (percent) out /= 100.0;
  return true;
}

}  // namespace

const char* diffHelpText() {
  return R"(usage: vkx3d diff A.png B.png [--out DIFF.png] [--threshold T]
                  [--max-mae M] [--max-share S] [--max-bias B]

Compares two images of the same size as the conformance tests do, in levels of 255 over R, G
and B: the mean absolute error, the largest difference, the share of pixels with a channel off
by more than T (default 16), the bias (the mean signed difference A - B per channel over the
interior of the surfaces, where both images are covered) and the PSNR.

  --out FILE       write a heat map of the differences (.png or .jpg): purple for a level or
                   two, red at 16, yellow at 48, white from 64 levels up, over a dark copy of A
  --threshold T    the level difference the share counts above (default 16)
  --max-mae M      fail when the MAE is above M
  --max-share S    fail when the share is above S (a fraction, or a percentage such as 2%)
  --max-bias B     fail when the largest |bias| of a channel is above B

exit codes: 0 within the limits given (or none given), 1 beyond them, 2 bad command line,
unreadable image or different sizes
)";
}

int runDiff(int argc, const char* const* argv) {
  std::vector<std::string> files;
  std::string out;
  int threshold = 16;
  std::optional<double> maxMae, maxShare, maxBias;
  for (int i = 1; i < argc; ++i) {
    std::string arg = argv[i], value;
    if (arg == "--help" || arg == "-h") return std::cout << diffHelpText(), kWithin;
    if (arg.rfind("--", 0) == 0 && arg.find('=') != std::string::npos) {
      value = arg.substr(arg.find('=') + 1);
      arg = arg.substr(0, arg.find('='));
    }
    auto take = [&]() {
      if (value.empty() && i + 1 < argc) value = argv[++i];
      return !value.empty();
    };
    double v = 0;
    if (arg == "--out") {
      if (!take()) return trouble("--out needs a file name");
      if (image::formatForPath(value) == image::FileFormat::Unknown || value == "-")
        return trouble("--out must name a .png, .jpg or .jpeg file, got '" + value + "'");
      out = value;
    } else if (arg == "--threshold") {
      if (!take() || !number(value, v) || v > 255 || v != std::floor(v))
        return trouble("--threshold must be a whole number of levels from 0 to 255");
      threshold = int(v);
    } else if (arg == "--max-mae" || arg == "--max-share" || arg == "--max-bias") {
      if (!take() || !number(value, v)) return trouble(arg + " must be a number of at least 0");
      (arg == "--max-mae" ? maxMae : arg == "--max-share" ? maxShare : maxBias) = v;
    } else if (arg.size() > 1 && arg[0] == '-') {
      return trouble("unknown option '" + arg + "' (try 'vkx3d diff --help')");
    } else {
      files.push_back(arg);
    }
  }
  if (files.size() != 2) return trouble("expected two images: vkx3d diff A.png B.png");
  auto a = image::readPng(files[0]);
  if (!a) return trouble("cannot read '" + files[0] + "' as a PNG or JPEG image");
  auto b = image::readPng(files[1]);
  if (!b) return trouble("cannot read '" + files[1] + "' as a PNG or JPEG image");
  if (a->width != b->width || a->height != b->height)
    return trouble("the images differ in size: '" + files[0] + "' is " + std::to_string(a->width) +
                   "x" + std::to_string(a->height) + ", '" + files[1] + "' is " +
                   std::to_string(b->width) + "x" + std::to_string(b->height));

  image::Difference d = image::compare(*a, *b, threshold);
  std::printf("MAE        %.3f levels\n", d.meanAbsoluteError);
  std::printf("largest    %d levels\n", d.maxDifference);
  std::printf("share >%-3d %.3f%% of pixels\n", threshold, d.shareOver * 100);
  std::printf("bias       R %+.3f  G %+.3f  B %+.3f levels (A - B over the interior, %.1f%% of "
              "the frame)\n",
              d.bias[0], d.bias[1], d.bias[2], d.interiorShare * 100);
  if (std::isinf(d.psnr)) std::printf("PSNR       inf (identical)\n");
  else std::printf("PSNR       %.2f dB\n", d.psnr);

  if (!out.empty() && !image::writeImage(out, image::heatMap(*a, *b)))
    return trouble("cannot write '" + out + "'");

  std::string over;
  char line[128];
  if (maxMae && d.meanAbsoluteError > *maxMae)
    std::snprintf(line, sizeof line, " MAE %.3f > %g;", d.meanAbsoluteError, *maxMae), over += line;
  if (maxShare && d.shareOver > *maxShare)
    std::snprintf(line, sizeof line, " share %.3f%% > %g%%;", d.shareOver * 100, *maxShare * 100), over += line;
  if (maxBias && d.maxAbsBias() > *maxBias)
    std::snprintf(line, sizeof line, " |bias| %.3f > %g;", d.maxAbsBias(), *maxBias), over += line;
  if (!over.empty()) {
    std::printf("beyond the limits:%s\n", over.c_str());
    return kBeyond;
  }
  if (maxMae || maxShare || maxBias) std::printf("within the limits\n");
  return kWithin;
}
