#include "app/commands.hpp"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <iostream>

#include "chain/results_file.hpp"
#include "io/input_file.hpp"
#include "io/json_input.hpp"

namespace stripview::app {

bool isBigInput(const std::string& path) {
    constexpr uintmax_t kProgressBytes = 16u << 20;
    std::error_code ec;
    const uintmax_t size = std::filesystem::file_size(path, ec);
    return !ec && size > kProgressBytes;
}

namespace {

std::string finite(std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (text.empty() || *end != '\0') return "";  // not a number: CLI11's own message
    return std::isfinite(v) ? "" : "expected a finite number, got " + text;
}

std::string decimal(const std::string& text, bool sign) {
    const size_t digits = sign && !text.empty() && text[0] == '-' ? 1 : 0;
    const bool leadingZero = text.size() > digits + 1 && text[digits] == '0';  // CLI11 reads 010 as octal 8
    if (text.size() > digits && !leadingZero && text.find_first_not_of("0123456789", digits) == std::string::npos)
        return "";
    return std::string("expected ") + (sign ? "an integer" : "a non-negative integer") +
           " in decimal digits (no leading 0), got " + text;
}

}  // namespace

void checkNumberOptions(CLI::App& app) {
    for (CLI::Option* o : app.get_options()) {
        const std::string full = o->get_type_name();  // "FLOAT:FLOAT in [0 - 3600]" with a check
        const std::string type = full.substr(0, full.find(':'));
        if (type == "FLOAT")
            o->check(CLI::Validator(finite, ""));
        else if (type == "INT" || type == "UINT")
            o->check(CLI::Validator([sign = type == "INT"](std::string& t) { return decimal(t, sign); }, ""));
    }
    for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) checkNumberOptions(*sub);
}

int reportFailures(const char* command, const std::string& inputName, const std::function<int()>& work) {
    const auto say = [command](const std::string& what) { std::cerr << "stripview " << command << ": " << what << "\n"; };
    try {
        return work();
    } catch (const InputError& e) {
        say(e.what());
    } catch (const FormatError& e) {
        say(e.what());
    } catch (const InputFileError& e) {
        say(e.what());
    } catch (const std::invalid_argument& e) {  // plate geometry the mesh generator refuses
        say(inputName + ": " + e.what());
    } catch (const std::exception& e) {
        say(e.what());
        return kExitFailure;
    }
    return kExitBadInput;
}

}  // namespace stripview::app
