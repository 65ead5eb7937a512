#include "web/platform/memory_facts.h"

#include <emscripten/heap.h>
#include <malloc.h>

namespace bcs::web {

nlohmann::json memory_facts() {
  // mallinfo walks dlmalloc's bins: cheap at the sizes the app reaches (it is read per state()).
  const struct mallinfo m = mallinfo();
  return {{"heapBytes", static_cast<double>(emscripten_get_heap_size())}, {"usedBytes", static_cast<double>(m.uordblks)}};
}

}  // namespace bcs::web
