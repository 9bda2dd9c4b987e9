#include "app/commands.hpp"

#include <cstdint>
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
