#include "web/platform/memory_facts.h"

#include <emscripten/heap.h>
#include <malloc.h>

namespace bcs::web {

std::int64_t memory_in_use() {
  // mallinfo walks dlmalloc's bins: cheap at the sizes the app reaches (read per state()).
  return static_cast<std::int64_t>(mallinfo().uordblks);
}

nlohmann::json memory_facts(std::int64_t budget_bytes) {
  return {{"heapBytes", static_cast<double>(emscripten_get_heap_size())},
          {"usedBytes", static_cast<double>(memory_in_use())},
          {"budgetBytes", static_cast<double>(budget_bytes)}};
}

}  // namespace bcs::web
