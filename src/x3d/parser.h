// X3D XML encoding -> node graph. Never throws on bad input: problems become diagnostics with
// file:line, unknown nodes and fields are skipped with a warning, and the rest is kept.
#pragma once
#include <string>
#include <string_view>

#include "x3d/diagnostics.h"
#include "x3d/nodes.h"

namespace x3d {

struct ParseResult {
  Scene scene;
  Diagnostics diagnostics;
  bool ok() const { return !diagnostics.hasErrors(); }
};

ParseResult parseFile(const std::string& path);
// `fileName` is only used in messages.
ParseResult parseString(std::string_view xml, const std::string& fileName = "<string>");

}  // namespace x3d
