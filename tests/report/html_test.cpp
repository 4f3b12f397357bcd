#include "gaitswarm/report/html.hpp"

#include <gtest/gtest.h>

#include <limits>

#include "gaitswarm/report/plots.hpp"
#include "gaitswarm/report/report.hpp"

namespace gaitswarm::report {
namespace {

TEST(Html, EscapesMarkupCharacters) {
  EXPECT_EQ(escape("<script>alert('x') & \"y\"</script>"),
            "&lt;script&gt;alert(&#39;x&#39;) &amp; &quot;y&quot;&lt;/script&gt;");
  EXPECT_EQ(escape("plain text 1.5"), "plain text 1.5");
  EXPECT_EQ(escape("&amp;"), "&amp;amp;");  // already-escaped text is escaped again, not trusted
}

TEST(Html, KeepsValidUtf8AndReplacesInvalidBytes) {
  EXPECT_EQ(escape("caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\xA4\x96"), "caf\xC3\xA9 \xE2\x86\x92 \xF0\x9F\xA4\x96");
  EXPECT_EQ(escape("a\xFF" "b"), "a\xEF\xBF\xBD" "b");
  EXPECT_EQ(escape("\xC0\xAF"), "\xEF\xBF\xBD\xEF\xBF\xBD");  // overlong '/'
  EXPECT_EQ(escape("\xED\xA0\x80"), "\xEF\xBF\xBD\xEF\xBF\xBD\xEF\xBF\xBD");  // UTF-16 surrogate
  EXPECT_EQ(escape("cut \xE2\x86"), "cut \xEF\xBF\xBD\xEF\xBF\xBD");  // truncated sequence
}

TEST(Html, ReplacesControlCharacters) {
  EXPECT_EQ(escape(std::string("a\0b\x1B[31m\x7F", 9)), "a?b?[31m?");
  EXPECT_EQ(escape("tab\tnl\n"), "tab\tnl\n");
}

TEST(Html, UrlSegment) {
  EXPECT_EQ(url_segment("report"), "report");
  EXPECT_EQ(url_segment("my run/\"x\"#1"), "my%20run%2F%22x%22%231");
  EXPECT_EQ(url_segment("caf\xC3\xA9"), "caf%C3%A9");
}

TEST(Html, Numbers) {
  EXPECT_EQ(format_number(1.0), "1");
  EXPECT_EQ(format_number(0.123456789), "0.123457");
  EXPECT_EQ(format_number(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_duration(12.34), "12.3 s");
  EXPECT_EQ(format_duration(187), "3 min 07 s");
  EXPECT_EQ(format_duration(3725), "1 h 02 min");
}

TEST(Html, GnuplotQuote) {
  EXPECT_EQ(gnuplot_quote("it's\nx"), "'it''s x'");
  EXPECT_EQ(gnuplot_quote("a\\b"), "'a\\b'");  // no escapes inside single quotes
}

TEST(Html, PageEscapesEverythingFromTheRun) {
  RunData run;
  run.dir = "/runs/<b>bold</b>";
  run.param_names = {"step<len>"};
  run.notes = {"note with <i>markup</i> & stuff"};
  Evaluation e;
  e.agent = "<img src=x onerror=alert(1)>";
  e.params = {0.5};
  e.fitness = e.cost = 3.25;
  run.evaluations = {e};
  run.config = nlohmann::json{{"algorithm", "</pre><script>x()</script>"}};
  PlotSet plots;
  plots.fitness.push_back({"fitness.png", "caption \"quoted\"", 1});
  const std::string page = render_page(run, plots, "my report");
  EXPECT_EQ(page.find("<img src=x"), std::string::npos);
  EXPECT_NE(page.find("&lt;img src=x onerror=alert(1)&gt;"), std::string::npos);
  EXPECT_EQ(page.find("<b>bold"), std::string::npos);
  EXPECT_EQ(page.find("<i>markup"), std::string::npos);
  EXPECT_EQ(page.find("<script>x()"), std::string::npos);
  EXPECT_NE(page.find("step&lt;len&gt;=0.5"), std::string::npos);
  EXPECT_NE(page.find("src=\"my%20report/fitness.png\""), std::string::npos);
  EXPECT_NE(page.find("alt=\"caption &quot;quoted&quot;\""), std::string::npos);
  EXPECT_NE(page.find("id=\"summary-evaluations\">1<"), std::string::npos);
  EXPECT_NE(page.find("id=\"gait-missing\""), std::string::npos);
}

}  // namespace
}  // namespace gaitswarm::report
