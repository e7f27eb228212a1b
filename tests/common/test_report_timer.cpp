// RunReport, Timer statistics and the Progress rule (common/).
#include "support/catch.hpp"

#include <cstdlib>

#include "rasterlab/progress.hpp"
#include "rasterlab/report.hpp"
#include "rasterlab/timer.hpp"

using namespace rasterlab;

namespace report_test {
RASTERLAB_COUNTER(triangles, "triangles");
RASTERLAB_COUNTER(never_counted, "never counted");
}  // namespace report_test

TEST_CASE("common.report.accumulates_stages_counts_and_omissions", "[common]") {
    RunReport r;
    r.add_time("setup", 1.5);
    r.add_time("raster", 2.0);
    r.add_time("setup", 0.5);
    r.add_count(report_test::triangles, 10);
    r.add_count(report_test::triangles, 5);
    r.left_out("shadow pass", "no light casts shadows");
    CHECK(r.time_ms("setup") == 2.0);
    CHECK(r.time_ms("raster") == 2.0);
    CHECK(r.time_ms("never") == 0.0);
    CHECK(r.count(report_test::triangles) == 15);
    CHECK(r.reported(report_test::triangles));
    CHECK_FALSE(r.reported(report_test::never_counted));
    // A counter the run never reported is an error, not 0 (a "must be 0" check cannot
    // pass because the counter was misspelt or left out).
    CHECK_THROWS_WITH(r.count(report_test::never_counted), Catch::Matchers::ContainsSubstring("never_counted") &&
                                                  Catch::Matchers::ContainsSubstring("never reported"));
    REQUIRE(r.counters().size() == 1);
    CHECK(r.counters()[0].first.id == "triangles");
    CHECK(r.counters()[0].second == 15);
    REQUIRE(r.omissions().size() == 1);
    CHECK(r.omissions()[0].first == "shadow pass");
    std::string text = r.format();
    // Stages keep their first-seen order; the total is their sum.
    CHECK(text.find("setup") < text.find("raster"));
    CHECK(text.find("4.000 ms") != std::string::npos);
    CHECK(text.find("shadow pass: no light casts shadows") != std::string::npos);
}

TEST_CASE("common.timer.summarize_median_min_max", "[common]") {
    TimingStats odd = summarize_ms({5, 1, 3});
    CHECK(odd.median_ms == 3);
    CHECK(odd.min_ms == 1);
    CHECK(odd.max_ms == 5);
    CHECK(odd.runs == 3);
    TimingStats even = summarize_ms({4, 1, 3, 2});
    CHECK(even.median_ms == 2.5);
    TimingStats none = summarize_ms({});
    CHECK(none.runs == 0);
    CHECK(none.median_ms == 0);
}

TEST_CASE("common.timer.time_runs_calls_warmup_plus_runs", "[common]") {
    int calls = 0;
    TimingStats s = time_runs([&] { ++calls; }, 4, 2);
    CHECK(calls == 6);
    CHECK(s.runs == 4);
    CHECK(s.min_ms >= 0);
    CHECK(s.min_ms <= s.median_ms);
    CHECK(s.median_ms <= s.max_ms);
}

TEST_CASE("common.progress.silent_under_ci", "[common]") {
    const char* old = std::getenv("CI");
    std::string saved = old ? old : "";
    setenv("CI", "true", 1);
    CHECK_FALSE(Progress::should_draw());
    Progress p("work", 10);
    CHECK_FALSE(p.enabled());
    p.advance(3);  // must not draw (nothing to check on a TTY here; it must not crash either)
    if (old)
        setenv("CI", saved.c_str(), 1);
    else
        unsetenv("CI");
}
