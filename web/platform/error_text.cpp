#include "web/platform/error_text.h"

#include <new>

namespace bcs::web {

std::string error_text(const std::exception& e) {
  if (dynamic_cast<const std::bad_alloc*>(&e)) return kOutOfMemoryText;
  return e.what();
}

}  // namespace bcs::web
