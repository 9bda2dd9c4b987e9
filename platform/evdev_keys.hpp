// Linux input key codes (evdev, also what Wayland's wl_keyboard sends) to the viewer's keys,
// for the DRM and Wayland backends, which have no keymap service of their own here.
#pragma once

#include <linux/input-event-codes.h>

#include "platform/surface.hpp"

namespace stripview::platform {

inline int keyFromEvdev(int code) {
    switch (code) {
        case KEY_SPACE: return ' ';
        case KEY_EQUAL: case KEY_KPPLUS: return '+';
        case KEY_MINUS: case KEY_KPMINUS: return '-';
        case KEY_LEFT: return KeyLeft;
        case KEY_RIGHT: return KeyRight;
        case KEY_UP: return KeyUp;
        case KEY_DOWN: return KeyDown;
        case KEY_HOME: return KeyHome;
        case KEY_END: return KeyEnd;
        case KEY_ESC: return KeyEscape;
        case KEY_1: return '1';
        case KEY_2: return '2';
        case KEY_3: return '3';
        case KEY_4: return '4';
        default: break;
    }
    // Letters: evdev codes follow the keyboard rows, not the alphabet.
    static const struct { int code; char c; } letters[] = {
        {KEY_Q, 'q'}, {KEY_E, 'e'}, {KEY_R, 'r'}, {KEY_O, 'o'}, {KEY_N, 'n'}, {KEY_C, 'c'},
        {KEY_M, 'm'}, {KEY_F, 'f'}, {KEY_S, 's'}, {KEY_L, 'l'},
    };
    for (const auto& l : letters)
        if (l.code == code) return l.c;
    return 0;
}

}  // namespace stripview::platform
