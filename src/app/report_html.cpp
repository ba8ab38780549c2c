#include "report_html.h"

#include <algorithm>
#include <cstdlib>
#include <vector>

#include <groundhog/io/text_format.h>

namespace groundhog::app::report_html {
namespace {

// The look shared by a run's report and a comparison's.
constexpr std::string_view kStyle = R"css(
:root { --ink: #1d2430; --muted: #5b6472; --line: #d8dce3; --accent: #2a6fdb; --panel: #f5f7fa; }
* { box-sizing: border-box; }
body { margin: 0; font: 15px/1.45 system-ui, -apple-system, "Segoe UI", Roboto, "DejaVu Sans", sans-serif;
       color: var(--ink); background: #fff; }
header { padding: 18px 28px 10px; border-bottom: 1px solid var(--line); }
header h1 { margin: 0 0 4px; font-size: 22px; }
header p { margin: 0; color: var(--muted); }
main { padding: 8px 28px 40px; max-width: 1700px; }
h2 { font-size: 18px; margin: 26px 0 10px; }
h3 { font-size: 15px; margin: 14px 0 6px; }
img { max-width: 100%; height: auto; }
table { border-collapse: collapse; font-variant-numeric: tabular-nums; }
th, td { border: 1px solid var(--line); padding: 3px 8px; text-align: left; }
td { white-space: nowrap; }
th { background: var(--panel); font-weight: 600; }
td.num { text-align: right; }
.scroll { overflow-x: auto; }
.muted { color: var(--muted); }
code { background: var(--panel); padding: 1px 4px; border-radius: 3px; font-size: 13px; }
)css";

bool is_number(std::string_view text) {
  if (text.empty()) return false;
  const std::string s(text);
  char* end = nullptr;
  std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size();
}

// **bold** or *italic* starting at `i`: appends it and returns where it ends; `i` when there is none.
std::size_t emphasis(std::string_view line, std::size_t i, std::string& out) {
  for (const std::string_view mark : {std::string_view("**"), std::string_view("*")}) {
    if (line.substr(i, mark.size()) != mark) continue;
    const std::size_t end = line.find(mark, i + mark.size());
    if (end == std::string_view::npos || end == i + mark.size()) continue;
    const std::string tag = mark.size() == 2 ? "strong" : "em";
    out += "<" + tag + ">" + escape(line.substr(i + mark.size(), end - i - mark.size())) + "</" + tag + ">";
    return end + mark.size();
  }
  return i;
}

// **bold**, *italic* and ![alt](src) within a line, the rest escaped.
std::string inline_text(std::string_view line) {
  std::string out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (line.substr(i, 2) == "![") {
      const std::size_t close = line.find("](", i);
      const std::size_t end = close == std::string_view::npos ? close : line.find(')', close);
      if (end != std::string_view::npos) {
        out += "<img alt=\"" + escape(line.substr(i + 2, close - i - 2)) + "\" src=\"" +
               escape(line.substr(close + 2, end - close - 2)) + "\">";
        i = end + 1;
        continue;
      }
    }
    if (const std::size_t next = emphasis(line, i, out); next != i) {
      i = next;
      continue;
    }
    out += escape(line.substr(i, 1));
    ++i;
  }
  return out;
}

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    lines.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return lines;
}

// The cells of a pipe table's row: "| a | b |" -> {"a", "b"}.
std::vector<std::string_view> pipe_cells(std::string_view row) {
  std::vector<std::string_view> cells;
  std::size_t start = row.find('|') + 1;
  while (start < row.size()) {
    const std::size_t end = row.find('|', start);
    if (end == std::string_view::npos) break;
    std::string_view cell = row.substr(start, end - start);
    while (!cell.empty() && cell.front() == ' ') cell.remove_prefix(1);
    while (!cell.empty() && cell.back() == ' ') cell.remove_suffix(1);
    cells.push_back(cell);
    start = end + 1;
  }
  return cells;
}

}  // namespace

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string script_safe(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (std::size_t i = 0; i < json.size(); ++i) {
    out += json[i];
    if (json[i] == '<' && i + 1 < json.size() && json[i + 1] == '/') out += '\\';
  }
  return out;
}

std::string page(std::string_view title, std::string_view body, std::string_view script,
                 std::string_view style) {
  std::string out = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>";
  out += escape(title);
  out += "</title>\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<style>";
  out += kStyle;
  out += style;
  out += "</style>\n</head>\n<body>\n";
  out += body;
  if (!script.empty()) {
    out += "<script>";
    out += script;
    out += "</script>\n";
  }
  out += "</body>\n</html>\n";
  return out;
}

std::string csv_table(std::string_view csv) {
  const auto records = io::parse_csv(std::string(csv));
  if (records.empty()) return {};
  std::string out = "<div class=\"scroll\"><table>\n<thead><tr>";
  for (const std::string& name : records[0]) out += "<th>" + escape(name) + "</th>";
  out += "</tr></thead>\n<tbody>\n";
  for (std::size_t r = 1; r < records.size(); ++r) {
    out += "<tr>";
    for (const std::string& cell : records[r])
      out += (is_number(cell) ? "<td class=\"num\">" : "<td>") + escape(cell) + "</td>";
    out += "</tr>\n";
  }
  out += "</tbody></table></div>\n";
  return out;
}

std::string markdown(std::string_view md) {
  std::string out;
  const std::vector<std::string_view> lines = split_lines(md);
  std::string paragraph;
  const auto end_paragraph = [&] {
    if (!paragraph.empty()) out += "<p>" + paragraph + "</p>\n";
    paragraph.clear();
  };
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view line = lines[i];
    if (line.empty()) {
      end_paragraph();
    } else if (line.front() == '#') {
      end_paragraph();
      std::size_t level = line.find_first_not_of('#');
      if (level == std::string_view::npos) level = line.size();
      const char tag[] = {'h', static_cast<char>('0' + std::min<std::size_t>(level, 3)), '\0'};
      out += std::string("<") + tag + ">" + inline_text(line.substr(std::min(level + 1, line.size()))) +
             "</" + tag + ">\n";
    } else if (line.front() == '|') {
      end_paragraph();
      out += "<div class=\"scroll\"><table>\n";
      bool header = true;
      for (; i < lines.size() && !lines[i].empty() && lines[i].front() == '|'; ++i) {
        const std::vector<std::string_view> cells = pipe_cells(lines[i]);
        if (!cells.empty() && cells[0].find_first_not_of("-: ") == std::string_view::npos) continue;
        out += "<tr>";
        for (const std::string_view cell : cells) {
          const char* tag = header ? "th" : (is_number(cell) ? "td class=\"num\"" : "td");
          out += std::string("<") + tag + ">" + inline_text(cell) + (header ? "</th>" : "</td>");
        }
        out += "</tr>\n";
        header = false;
      }
      --i;
      out += "</table></div>\n";
    } else if (line.substr(0, 2) == "- ") {
      end_paragraph();
      out += "<ul>\n";
      for (; i < lines.size() && lines[i].substr(0, 2) == "- "; ++i)
        out += "<li>" + inline_text(lines[i].substr(2)) + "</li>\n";
      --i;
      out += "</ul>\n";
    } else {
      if (!paragraph.empty()) paragraph += '\n';
      paragraph += inline_text(line);
    }
  }
  end_paragraph();
  return out;
}

}  // namespace groundhog::app::report_html
