# garcia_view: what `arena view` and `arena export --mcap` make of an episode directory: the
# self-contained replay.html page and the MCAP recording.
#
# The page's template (replay.html, its CSS and scripts) stays in its own files; at configure
# time they become string constants of the generated replay_assets.cc (re-run when they change).
set(GARCIA_REPLAY_ASSETS replay.html replay.css replay_model.js replay_arena.js
                         replay_timeline.js replay_ui.js)
foreach(asset ${GARCIA_REPLAY_ASSETS})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${CMAKE_CURRENT_SOURCE_DIR}/${asset})
endforeach()
file(READ replay.html GARCIA_REPLAY_HTML)
file(READ replay.css GARCIA_REPLAY_CSS)
set(GARCIA_REPLAY_JS "")
foreach(script replay_model.js replay_arena.js replay_timeline.js replay_ui.js)
  file(READ ${script} part)
  string(APPEND GARCIA_REPLAY_JS "${part}")
endforeach()
configure_file(replay_assets.cc.in ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cc @ONLY)

add_library(garcia_view
  arena_geometry.cc
  episode_files.cc
  mcap_export.cc
  mcap_scene.cc
  replay_data.cc
  replay_page.cc
  ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cc
)
target_include_directories(garcia_view PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_view PUBLIC garcia_episode garcia_mcap nlohmann_json::nlohmann_json
                                  PRIVATE garcia_warnings)
