#pragma once
// The wasm module's memory as state().memory reports it: the size of its linear memory
// (which only ever grows) and the bytes malloc has handed out and not taken back. Tests use
// them to see that refused inputs leak nothing (tests/browser/bad_input_page.test.mjs).
#include <cstdint>

#include <nlohmann/json.hpp>

namespace bcs::web {

// Bytes malloc has handed out and not taken back (what a scene's memory budget counts).
std::int64_t memory_in_use();

// {heapBytes, usedBytes, budgetBytes} (budgetBytes: the scene's cover budget, 0 for none)
nlohmann::json memory_facts(std::int64_t budget_bytes);

}  // namespace bcs::web
