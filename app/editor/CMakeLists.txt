# ptnav_app_editor: the scenario as a live document, the editing session behind the control
# channel, and the editable scenario in the viewer. Uses net, rerun, config and core.
add_library(ptnav_app_editor)
target_sources(ptnav_app_editor PRIVATE
  scenario_document.cpp
  edit_session.cpp
  scenario_viewer.cpp
)
target_link_libraries(ptnav_app_editor PUBLIC ptnav_app_net ptnav_app_rerun ptnav_app_config ptnav_core
  nlohmann_json::nlohmann_json fmt::fmt)
ptnav_warnings(ptnav_app_editor)
