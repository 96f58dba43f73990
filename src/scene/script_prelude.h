// The ECMAScript prelude every Script runs first (script_prelude.cpp). Not part of the interface.
#pragma once

namespace scene::detail {
extern const char* const kScriptPrelude;
}
