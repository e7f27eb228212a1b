#include "rasterlab/report.hpp"

#include <fmt/format.h>

#include "rasterlab/json.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

namespace rasterlab {
namespace {
template <class V>
V* find(std::vector<std::pair<std::string, V>>& v, const std::string& key) {
    for (auto& kv : v)
        if (kv.first == key) return &kv.second;
    return nullptr;
}
template <class V>
const V* find(const std::vector<std::pair<std::string, V>>& v, const std::string& key) {
    for (const auto& kv : v)
        if (kv.first == key) return &kv.second;
    return nullptr;
}
std::pair<Counter, long long>* find(std::vector<std::pair<Counter, long long>>& v, const Counter& c) {
    for (auto& kv : v)
        if (kv.first.id == c.id) return &kv;
    return nullptr;
}
const std::pair<Counter, long long>* find(const std::vector<std::pair<Counter, long long>>& v, const Counter& c) {
    for (const auto& kv : v)
        if (kv.first.id == c.id) return &kv;
    return nullptr;
}
double now_ms() {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch())
        .count();
}
}  // namespace

void RunReport::add_time(const std::string& stage, double ms) {
    if (double* t = find(stages_, stage))
        *t += ms;
    else
        stages_.emplace_back(stage, ms);
}

void RunReport::add_count(const Counter& counter, long long n) {
    if (auto* c = find(counters_, counter))
        c->second += n;
    else
        counters_.emplace_back(counter, n);
}

void RunReport::left_out(const std::string& what, const std::string& why) { omitted_.emplace_back(what, why); }

double RunReport::time_ms(const std::string& stage) const {
    const double* t = find(stages_, stage);
    return t ? *t : 0.0;
}

long long RunReport::count(const Counter& counter) const {
    const auto* c = find(counters_, counter);
    if (!c) throw std::logic_error("run report: the counter " + std::string(counter.id) + " (\"" +
                                   std::string(counter.text) + "\") was never reported by this run");
    return c->second;
}

bool RunReport::reported(const Counter& counter) const { return find(counters_, counter) != nullptr; }

std::string RunReport::format() const {
    std::string out;
    double total = 0;
    for (const auto& [name, ms] : stages_) total += ms;
    std::size_t w = 5;
    for (const auto& [name, ms] : stages_) w = std::max(w, name.size());
    for (const auto& [c, n] : counters_) w = std::max(w, c.text.size());
    if (!stages_.empty()) {
        out += "time\n";
        for (const auto& [name, ms] : stages_)
            out += fmt::format("  {:<{}}  {:10.3f} ms  {:5.1f} %\n", name, w, ms,
                               total > 0 ? 100.0 * ms / total : 0.0);
        out += fmt::format("  {:<{}}  {:10.3f} ms\n", "total", w, total);
    }
    if (!counters_.empty()) {
        out += "counts\n";
        for (const auto& [c, n] : counters_) out += fmt::format("  {:<{}}  {:>12}\n", c.text, w, n);
    }
    if (!omitted_.empty()) {
        out += "left out\n";
        for (const auto& [what, why] : omitted_) out += fmt::format("  {}: {}\n", what, why);
    }
    return out;
}

std::string RunReport::to_json() const {
    std::string s = "{\"stages\":[";
    for (std::size_t i = 0; i < stages_.size(); ++i)
        s += fmt::format("{}{{\"name\":{},\"ms\":{}}}", i ? "," : "", json_string(stages_[i].first),
                         std::isfinite(stages_[i].second) ? fmt::format("{}", stages_[i].second) : std::string("null"));
    s += "],\"counters\":{";
    for (std::size_t i = 0; i < counters_.size(); ++i)
        s += fmt::format("{}{}:{}", i ? "," : "", json_string(counters_[i].first.id), counters_[i].second);
    s += "},\"left_out\":[";
    for (std::size_t i = 0; i < omitted_.size(); ++i)
        s += fmt::format("{}{{\"what\":{},\"why\":{}}}", i ? "," : "", json_string(omitted_[i].first),
                         json_string(omitted_[i].second));
    return s + "]}";
}

ScopedStage::ScopedStage(RunReport& report, std::string stage)
    : report_(report), stage_(std::move(stage)), start_ms_(now_ms()) {}

ScopedStage::~ScopedStage() { report_.add_time(stage_, now_ms() - start_ms_); }

}  // namespace rasterlab
