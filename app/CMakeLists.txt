add_executable(passage-cli cli_main.cpp cli/Commands.h cli/VoyageArgs.cpp cli/PlanCommand.cpp
                           cli/SweepCommand.cpp cli/EvaluateCommand.cpp)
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
