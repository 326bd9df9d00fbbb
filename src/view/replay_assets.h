// The replay page's template, compiled in from src/view/replay.html, replay.css and the
// replay_*.js scripts (CMake generates the definitions: replay_assets.cc.in).
#pragma once

namespace garcia::view {

// The HTML skeleton with the markers @TITLE@, @CSS@, @JS@ and @DATA@ (replay_page.cc fills them).
const char* replay_html_template();
const char* replay_css();  // the stylesheet
const char* replay_js();   // the four scripts, concatenated in load order

}  // namespace garcia::view
