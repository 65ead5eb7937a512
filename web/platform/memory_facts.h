#pragma once
// The wasm module's memory as state().memory reports it: the size of its linear memory
// (which only ever grows) and the bytes malloc has handed out and not taken back. Tests use
// them to see that refused inputs leak nothing (tests/browser/bad_input_page.test.mjs).
#include <nlohmann/json.hpp>

namespace bcs::web {

// {heapBytes, usedBytes}
nlohmann::json memory_facts();

}  // namespace bcs::web
