// Force-included into every C++ file of the Emscripten build (cmake/Emscripten.cmake).
//
// Workaround: Debian's Emscripten 3.1.6 ships libc++ 13, which has no floating-point
// std::to_chars (it came in libc++ 14), so `std::to_chars(first, last, double)` resolves to
// the deleted bool overload and the code that writes CSV and mesh files does not compile.
// This adds the two plain overloads with the standard's meaning: the shortest text that
// reads back to the same value, fixed or scientific whichever is shorter (fixed on a tie),
// exponents as printf writes them ("1e-05"). Gone with any libc++ that has its own.
#pragma once

#include <charconv>

#if defined(_LIBCPP_VERSION) && _LIBCPP_VERSION < 14000

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace stripview_compat {

inline std::to_chars_result shortestChars(char* first, char* last, double v, bool isFloat) {
    char out[64];
    size_t n = 0;
    if (std::isnan(v)) {
        n = size_t(std::snprintf(out, sizeof out, "%s", std::signbit(v) ? "-nan" : "nan"));
    } else if (std::isinf(v)) {
        n = size_t(std::snprintf(out, sizeof out, "%s", v < 0 ? "-inf" : "inf"));
    } else {
        // The fewest significant digits that read back exactly: %.{p-1}e is correctly rounded.
        char sci[40];
        int digits = 1;
        for (; digits < 17; ++digits) {
            std::snprintf(sci, sizeof sci, "%.*e", digits - 1, v);
            const double back = std::strtod(sci, nullptr);
            if (isFloat ? float(back) == float(v) : back == v) break;
        }
        std::snprintf(sci, sizeof sci, "%.*e", digits - 1, v);
        // sci = [-]d[.ddd]e(+|-)XX: the digit string and the decimal exponent.
        const char* p = sci;
        std::string sign = *p == '-' ? "-" : "";
        if (*p == '-') ++p;
        std::string d;
        for (; *p != 'e'; ++p)
            if (*p != '.') d += *p;
        const int exponent = std::atoi(p + 1);
        std::string fixed = sign;
        const int count = int(d.size());
        if (exponent >= count - 1) {  // an integer: its exact digits, as libstdc++ writes them
            char whole[320];
            std::snprintf(whole, sizeof whole, "%.0f", v);
            fixed = whole;
        } else if (exponent >= 0) {
            fixed += d.substr(0, size_t(exponent + 1)) + "." + d.substr(size_t(exponent + 1));
        } else {
            fixed += "0." + std::string(size_t(-exponent - 1), '0') + d;
        }
        const std::string scientific = std::string(sci);
        const std::string& best = fixed.size() <= scientific.size() ? fixed : scientific;
        n = best.size();
        std::memcpy(out, best.data(), n);
    }
    if (size_t(last - first) < n) return {last, std::errc::value_too_large};
    std::memcpy(first, out, n);
    return {first + n, std::errc()};
}

}  // namespace stripview_compat

namespace std {
inline to_chars_result to_chars(char* first, char* last, double value) {
    return stripview_compat::shortestChars(first, last, value, false);
}
inline to_chars_result to_chars(char* first, char* last, float value) {
    return stripview_compat::shortestChars(first, last, double(value), true);
}
}  // namespace std

#endif
