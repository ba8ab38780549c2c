#include "origins.h"

#include <functional>

namespace groundhog::scenario::detail {

std::optional<io::StrictNode> Origins::innermost_section(const void* field) const {
  const auto* at = static_cast<const std::byte*>(field);
  // std::less orders any two pointers; the built-in < need not for unrelated objects.
  const std::less<const std::byte*> before;
  std::optional<io::StrictNode> found;
  std::ptrdiff_t smallest = 0;
  for (const auto& [span, node] : sections_) {
    if (before(at, span.first)) break;
    const std::ptrdiff_t size = span.second - span.first;  // within one section: defined
    if (before(at, span.second) && (!found || size < smallest)) {
      found = node;
      smallest = size;
    }
  }
  return found;
}

void Origins::fail(const ConfigProblem& problem, const io::StrictNode& root) const {
  if (const auto it = fields_.find({problem.field, problem.type}); it != fields_.end()) {
    const io::StrictNode& node = it->second;
    // The number as the file wrote it, not as it was converted (degrees, per minute).
    const std::string value = problem.value.empty() ? ""
                              : node.is_scalar()    ? node.node().Scalar()
                                                    : problem.value;
    node.fail(problem.what + (value.empty() ? "" : ", not " + value));
  }
  // Left at its default: at its section, named within it; else at the document, named in full.
  if (const std::optional<io::StrictNode> section = innermost_section(problem.field)) {
    ConfigProblem named = problem;
    named.key = problem.key.substr(problem.key.rfind('.') + 1);  // npos + 1 is 0
    section->fail(named.message());
  }
  root.fail(problem.message());
}

}  // namespace groundhog::scenario::detail
