// `vkx3d diff A.png B.png [...]`: the conformance metrics (image/compare.h) for two images.
#pragma once

// argv[0] is "diff". Exit codes: 0 within the limits given (or none given), 1 beyond them,
// 2 trouble: a bad command line, an unreadable image, or images of different sizes (as cmp
// and diff do, so a script can tell "different" from "could not compare").
int runDiff(int argc, const char* const* argv);

const char* diffHelpText();
