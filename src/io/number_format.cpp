#include "io/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <fmt/format.h>

namespace stripview {

namespace {

constexpr double kExpBelow = 1e-3, kExpFrom = 1e5;  // magnitudes written with an exponent

std::string notFinite(double v) { return std::isnan(v) ? "nan" : v < 0 ? "-inf" : "inf"; }

// "-0.000" -> "0.000": a negative value that rounded to zero is shown as zero.
void dropNegativeZero(std::string& s) {
    if (s.empty() || s[0] != '-') return;
    const size_t end = std::min(s.find('e'), s.size());
    if (s.find_first_of("123456789") >= end) s.erase(0, 1);
}

int decade(double a) { return int(std::floor(std::log10(a) + 1e-9)); }

// The zeros at the end of the fraction of s (before an exponent), or -1 with no fraction.
int trailingZeros(const std::string& s) {
    const size_t end = std::min(s.find('e'), s.size()), dot = s.find('.');
    if (dot == std::string::npos || dot > end) return -1;
    int n = 0;
    for (size_t i = end; i > dot + 1 && s[i - 1] == '0'; --i) ++n;
    return n;
}

void dropZeros(std::string& s, int n) {
    const size_t end = std::min(s.find('e'), s.size()), dot = s.find('.');
    if (n <= 0 || dot == std::string::npos || dot > end) return;
    const size_t from = end - size_t(n) == dot + 1 ? dot : end - size_t(n);  // all gone: the point too
    s.erase(from, end - from);
}

}  // namespace

std::vector<std::string> tickLabels(const std::vector<double>& ticks, int significant) {
    significant = std::clamp(significant, 1, 17);
    double big = 0, step = std::numeric_limits<double>::infinity();
    const double* prev = nullptr;
    for (const double& t : ticks) {
        if (!std::isfinite(t)) continue;
        big = std::max(big, std::abs(t));
        if (prev && t != *prev) step = std::min(step, std::abs(t - *prev));
        prev = &t;
    }
    const bool gap = std::isfinite(step) && step > 0;
    const bool exponent = big != 0 && (big < kExpBelow || big >= kExpFrom);
    const int e = big != 0 ? decade(big) : 0;
    int digits = exponent ? significant - 1 : std::max(0, significant - 1 - e);
    if (gap) digits = std::max(digits, exponent ? e - decade(step) : -decade(step));
    digits = std::clamp(digits, 0, 17);

    std::vector<std::string> out;
    out.reserve(ticks.size());
    int common = std::numeric_limits<int>::max();
    for (double t : ticks) {
        if (!std::isfinite(t)) {
            out.push_back(notFinite(t));
            continue;
        }
        if (gap && std::abs(t) < step * 1e-9) t = 0;  // -0, and 1e-17 where the ticks cross 0
        if (t == 0 && exponent) {
            out.push_back("0");
            continue;
        }
        std::string s = exponent ? fmt::format("{:.{}e}", t, digits) : fmt::format("{:.{}f}", t, digits);
        dropNegativeZero(s);
        common = std::min(common, trailingZeros(s));
        out.push_back(std::move(s));
    }
    if (common != std::numeric_limits<int>::max())
        for (std::string& s : out)
            if (std::isdigit(static_cast<unsigned char>(s.back())) && s != "0") dropZeros(s, common);
    return out;
}

std::string formatValue(double v, int significant) { return tickLabels({v}, significant).front(); }

std::string formatFixed(double v, int decimals) {
    if (!std::isfinite(v)) return notFinite(v);
    std::string s = fmt::format("{:.{}f}", v, std::clamp(decimals, 0, 17));
    dropNegativeZero(s);
    return s;
}

void appendExact(std::string& out, double v) {
    if (!std::isfinite(v)) out += notFinite(v);
    else fmt::format_to(std::back_inserter(out), "{}", v);
}

void appendExact(std::string& out, float v) {
    if (!std::isfinite(v)) out += notFinite(v);
    else fmt::format_to(std::back_inserter(out), "{}", v);
}

std::string exactNumber(double v) {
    std::string s;
    appendExact(s, v);
    return s;
}

std::string exactFloat(float v) {
    std::string s;
    appendExact(s, v);
    return s;
}

}  // namespace stripview
