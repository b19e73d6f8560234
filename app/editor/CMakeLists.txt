# app/editor: the scenario as a live document, and `ptnav edit`.
target_sources(ptnav_app PRIVATE
  scenario_document.cpp
  edit_session.cpp
  scenario_viewer.cpp
)
