// The Viewer facade's GL-free parts (viewer/viewer.hpp, viewer/viewer_types.hpp): what a host
// that embeds the viewer reads without a context: the settings vocabulary, the status as JSON,
// the playback commands by name.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "io/json_input.hpp"
#include "viewer/settings.hpp"
#include "viewer/viewer.hpp"

namespace viewer_facade_test {

using namespace stripview;

TEST(ViewerFacade, TheSettingsTableIsTheVocabularyKeyForKey) {
    const nlohmann::json j = nlohmann::json::parse(Viewer::settingsTable());
    const std::vector<SettingKey>& keys = settingKeys();
    ASSERT_TRUE(j.is_array());
    ASSERT_EQ(j.size(), keys.size());
    for (size_t i = 0; i < keys.size(); ++i) {
        EXPECT_EQ(j[i]["name"], keys[i].name);
        EXPECT_EQ(j[i]["default"], settingDefault(keys[i])) << keys[i].name;
        EXPECT_EQ(j[i]["choices"].size(), keys[i].choices.size()) << keys[i].name;
    }
}

TEST(ViewerFacade, TheStatusAsJsonCarriesWhatWasDrawn) {
    ViewerStatus st;
    st.plates = 12;
    st.stats.drawCalls = 7;
    st.stats.vertices = 4321;
    st.selection = {3, 5};
    st.range = RangeMode::Frame;
    st.legend = Legend{};
    st.legend->title = "stress [MPa]";
    const nlohmann::json j = nlohmann::json::parse(statusJson(st));
    EXPECT_EQ(j["plates"], 12);
    EXPECT_EQ(j["stats"]["drawCalls"], 7);
    EXPECT_EQ(j["stats"]["vertices"], 4321);
    EXPECT_EQ(j["selection"], nlohmann::json::array({3, 5}));
    EXPECT_EQ(j["legend"]["range"], "frame");
    EXPECT_EQ(j["legend"]["title"], "stress [MPa]");
    EXPECT_TRUE(j["picked"].is_null());
}

TEST(ViewerFacade, CommandsByName) {
    EXPECT_EQ(parseCommand("play"), Command::Play);
    EXPECT_EQ(parseCommand("prev"), Command::Previous);
    EXPECT_EQ(parseCommand("fit"), Command::Fit);
    EXPECT_THROW(parseCommand("rewind"), InputError);
}

}  // namespace viewer_facade_test
