#include "io/ticks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "io/number_format.hpp"

namespace stripview {

namespace {

// A step m * 10^k, m in {1, 2, 5}: tick n is n m 10^k, computed so that round numbers are
// exact where doubles have them (1e-9 * 3 is not 3e-9; 3 / 1e9 is).
struct Step {
    int m = 1, k = 0;
    double p10(int e) const { return std::pow(10.0, double(e)); }
    double value() const { return tick(1); }
    double tick(long long n) const { return k >= 0 ? double(n * m) * p10(k) : double(n * m) / p10(-k); }
};

// x / step with a difference of rounding from a whole number taken as that number.
double inSteps(double x, double step) {
    const double q = x / step, r = std::round(q);
    return std::abs(q - r) <= 1e-9 * std::max(1.0, std::abs(q)) ? r : q;
}

int decadeOf(double a) {
    const double l = std::log10(a), r = std::round(l);
    return int(std::abs(l - r) < 1e-12 ? r : std::floor(l));
}

// The steps worth trying for a range of width w: from a hundredth of it to five times it.
std::vector<Step> stepsFor(double w) {
    std::vector<Step> steps;
    const int d = decadeOf(w);
    for (int k = d - 2; k <= d + 1; ++k)
        for (int m : {1, 2, 5}) steps.push_back({m, k});
    return steps;
}

void sane(double& lo, double& hi) {
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = 0, hi = 1;
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) {
        const double d = lo != 0 ? std::abs(lo) * 0.1 : 1;
        lo -= d;
        hi += d;
    }
}

void label(AxisTicks& t, const Step& s, NumberFormat format) {
    const double big = t.values.empty() ? 0 : std::max(std::abs(t.values.front()), std::abs(t.values.back()));
    int e = 0;
    if (big > 0 && format != NumberFormat::Fixed) {
        const int d = decadeOf(big);
        if (format == NumberFormat::Scientific || big < 1e-3 || big >= 1e5) e = d;
    }
    t.exponent = e;
    const int decimals = std::clamp(e - s.k, 0, 17);
    for (double v : t.values) {
        const long long n = std::llround(inSteps(v, s.value()));
        const double mantissa = s.k - e >= 0 ? double(n * s.m) * std::pow(10.0, double(s.k - e))
                                             : double(n * s.m) / std::pow(10.0, double(e - s.k));
        t.labels.push_back(formatFixed(mantissa, decimals));
    }
}

AxisTicks make(double lo, double hi, const Step& s, long long a, long long b, NumberFormat format) {
    AxisTicks t;
    t.lo = lo;
    t.hi = hi;
    t.step = s.value();
    for (long long n = a; n <= b; ++n) t.values.push_back(s.tick(n));
    label(t, s, format);
    return t;
}

}  // namespace

const char* numberFormatName(NumberFormat f) {
    return f == NumberFormat::Fixed ? "fixed" : f == NumberFormat::Scientific ? "scientific" : "auto";
}

AxisTicks widenedTicks(double lo, double hi, const TickOptions& options) {
    sane(lo, hi);
    const int count = std::clamp(options.count, 3, 15), fewest = count - 1, most = count + 1;
    const bool symmetric = lo == -hi;
    bool found = false;
    Step best;
    long long bestA = 0, bestB = 0;
    double bestSpan = 0;
    for (const Step& s : stepsFor(hi - lo)) {
        long long a = (long long)std::floor(inSteps(lo, s.value())), b = (long long)std::ceil(inSteps(hi, s.value()));
        while (b - a + 1 < fewest) {
            if (symmetric) --a, ++b;
            else if (a >= 0 || (b > 0 && std::llabs(b) >= std::llabs(a))) ++b;  // away from zero
            else --a;
        }
        const long long n = b - a + 1;
        if (n > most) continue;
        const double span = s.tick(b - a);
        const bool shorter = span < bestSpan * (1 - 1e-9);
        const bool asShort = !shorter && span <= bestSpan * (1 + 1e-9);
        if (!found || shorter || (asShort && std::llabs(n - count) < std::llabs(bestB - bestA + 1 - count))) {
            found = true;
            best = s;
            bestA = a;
            bestB = b;
            bestSpan = span;
        }
    }
    return make(best.tick(bestA), best.tick(bestB), best, bestA, bestB, options.format);
}

AxisTicks ticksInside(double lo, double hi, const TickOptions& options) {
    sane(lo, hi);
    const int count = std::clamp(options.count, 3, 15), fewest = count - 1, most = count + 1;
    Step best;
    long long bestA = 0, bestB = -1, bestMiss = -1;
    for (const Step& s : stepsFor(hi - lo)) {
        const long long a = (long long)std::ceil(inSteps(lo, s.value())), b = (long long)std::floor(inSteps(hi, s.value()));
        const long long n = b - a + 1;
        // Outside the band: how far; inside: how far from the count wanted. Steps go from fine
        // to coarse: a tie goes to the coarser step (fewer labels to crowd an axis).
        const long long miss = n < fewest ? (fewest - n) * 100 : n > most ? (n - most) * 100 : std::llabs(n - count);
        if (bestMiss < 0 || miss <= bestMiss) best = s, bestA = a, bestB = b, bestMiss = miss;
    }
    return make(lo, hi, best, bestA, bestB, options.format);
}

std::string powerOfTen(int exponent) {
    if (exponent == 0) return "";
    static const char* const kDigits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    std::string digits, t = "×10";
    for (int e = std::abs(exponent); e > 0; e /= 10) digits = kDigits[e % 10] + digits;
    return t + (exponent < 0 ? "⁻" : "") + digits;
}

std::string scaledTitle(const std::string& title, int exponent) {
    if (exponent == 0) return title;
    const std::string p = powerOfTen(exponent);
    const size_t open = title.rfind('[');
    if (!title.empty() && title.back() == ']' && open != std::string::npos)
        return title.substr(0, open + 1) + p + " " + title.substr(open + 1);
    return title.empty() ? p : title + " [" + p + "]";
}

}  // namespace stripview
