// Text placed in the report's HTML: one escape for every part of the page.
#pragma once

#include <string>

namespace sssp::sweep {

/// `text` with &, <, > and " written as entities, for element content and
/// double-quoted attribute values.
std::string HtmlEscape(const std::string& text);

}  // namespace sssp::sweep
