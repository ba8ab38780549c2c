// The pieces report pages are made of: escaping, tables and the Markdown of table.md.
#include "report_html.h"

#include <string>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace {

namespace html = groundhog::app::report_html;
using ::testing::HasSubstr;
using ::testing::Not;

TEST(ReportHtml, EscapesMarkupAndQuotes) {
  EXPECT_EQ(html::escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
}

TEST(ReportHtml, ScriptDataCannotCloseItsElement) {
  EXPECT_EQ(html::script_safe(R"({"name":"</script><b>"})"), R"({"name":"<\/script><b>"})");
}

TEST(ReportHtml, PagesFetchNothing) {
  const std::string page = html::page("t", "<p>x</p>", "let a = 1;");
  EXPECT_THAT(page, Not(HasSubstr("http")));
  EXPECT_THAT(page, HasSubstr("<script>let a = 1;</script>"));
}

TEST(ReportHtml, CsvBecomesATableWithNumbersAlignedRight) {
  const std::string table = html::csv_table("day,weekday\n1,Mon\n");
  EXPECT_THAT(table, HasSubstr("<th>day</th><th>weekday</th>"));
  EXPECT_THAT(table, HasSubstr("<td class=\"num\">1</td><td>Mon</td>"));
}

TEST(ReportHtml, MarkdownTablesDropTheirRuleRow) {
  const std::string out = html::markdown("| model | n |\n|---|---|\n| a <b> | 2 |\n");
  EXPECT_THAT(out, HasSubstr("<tr><th>model</th><th>n</th></tr>"));
  EXPECT_THAT(out, HasSubstr("<tr><td>a &lt;b&gt;</td><td class=\"num\">2</td></tr>"));
  EXPECT_THAT(out, Not(HasSubstr("---")));
}

TEST(ReportHtml, MarkdownHeadingsListsImagesAndEmphasis) {
  const std::string out =
      html::markdown("## Headline\n\n- one\n- **two**\n\n![hurt](hurt.png)\nsee *this*\n");
  EXPECT_THAT(out, HasSubstr("<h2>Headline</h2>"));
  EXPECT_THAT(out, HasSubstr("<ul>\n<li>one</li>\n<li><strong>two</strong></li>\n</ul>"));
  EXPECT_THAT(out, HasSubstr("<p><img alt=\"hurt\" src=\"hurt.png\">\nsee <em>this</em></p>"));
}

}  // namespace
