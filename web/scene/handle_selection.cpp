#include "web/scene/handle_selection.h"

#include <algorithm>

namespace bcs::web {

bool HandleSelection::contains(int face) const { return std::binary_search(faces_.begin(), faces_.end(), face); }

void HandleSelection::toggle(int face) {
  const auto it = std::lower_bound(faces_.begin(), faces_.end(), face);
  if (it != faces_.end() && *it == face) faces_.erase(it);
  else faces_.insert(it, face);
}

void HandleSelection::add(const std::vector<int>& faces) {
  faces_.insert(faces_.end(), faces.begin(), faces.end());
  std::sort(faces_.begin(), faces_.end());
  faces_.erase(std::unique(faces_.begin(), faces_.end()), faces_.end());
}

void HandleSelection::follow(const VerifiedCover* cover) {
  if (cover != cover_) faces_.clear();
  cover_ = cover;
}

}  // namespace bcs::web
