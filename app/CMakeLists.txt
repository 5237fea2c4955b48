add_executable(passage-cli cli_main.cpp)
target_link_libraries(passage-cli PRIVATE passage_core)
install(TARGETS passage-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(PASSAGE_BUILD_GUI)
  qt_add_executable(passage gui_main.cpp)
  target_link_libraries(passage PRIVATE passage_ui passage_core Qt6::Widgets)
  install(TARGETS passage RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
