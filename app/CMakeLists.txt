add_executable(passage-cli cli_main.cpp cli/Commands.h cli/VoyageArgs.cpp cli/PlanCommand.cpp
                           cli/SweepCommand.cpp cli/EvaluateCommand.cpp cli/PortsCommand.cpp
                           cli/BatchCommand.cpp)
target_include_directories(passage-cli PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(passage-cli PRIVATE passage_core)
target_compile_definitions(passage-cli PRIVATE PASSAGE_CLI_VERSION="${PROJECT_VERSION}")
install(TARGETS passage-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(PASSAGE_BUILD_GUI)
  qt_add_executable(passage gui_main.cpp)
  target_link_libraries(passage PRIVATE passage_ui passage_core Qt6::Widgets)
  target_compile_definitions(passage PRIVATE PASSAGE_VERSION="${PROJECT_VERSION}")
  install(TARGETS passage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

# Makes resources/ports/ports.json from the sea-ports data, the selection of
# main ports and the shipped land (resources/ports/SOURCE.md). A tool for the
# maintainers, not installed: `ninja derive-ports` rewrites the file in the
# source tree.
add_executable(passage-derive-ports tools/passage-derive-ports.cpp)
target_link_libraries(passage-derive-ports PRIVATE passage_ports passage_land)
set_target_properties(passage-derive-ports PROPERTIES AUTOMOC OFF)
add_custom_target(derive-ports
  COMMAND passage-derive-ports
          "${CMAKE_CURRENT_SOURCE_DIR}/tools/ports/sea-ports-0.0.9.ports.json"
          "${CMAKE_CURRENT_SOURCE_DIR}/tools/ports/main-ports.txt"
          "${PASSAGE_RESOURCE_DIR}/ports/ports.json"
  WORKING_DIRECTORY "${CMAKE_SOURCE_DIR}"
  COMMENT "Deriving the sea approach points of resources/ports/ports.json"
  VERBATIM)
