#pragma once

#include <string>
#include <string_view>

namespace groundhog::app::report_html {

/// Text made safe inside HTML elements and attribute values.
std::string escape(std::string_view text);

/// JSON text made safe inside a <script> element: "</" becomes "<\/", which JSON reads back the same.
std::string script_safe(std::string_view json);

/// A whole page: one file, its style inline, nothing fetched from a network. `body` is HTML; `script`, if
/// any, goes last, inline; `style` is added to the common one.
std::string page(std::string_view title, std::string_view body, std::string_view script = {},
                 std::string_view style = {});

/// A CSV text (its first row the header) as a <table>; cells that read as numbers are aligned right.
std::string csv_table(std::string_view csv);

/// The Markdown that table.md is written in, as HTML: headings (#, ##, ###), paragraphs, bullet lists, pipe
/// tables, images, **bold** and *italic*. Anything else is kept as text.
std::string markdown(std::string_view md);

}  // namespace groundhog::app::report_html
