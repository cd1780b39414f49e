# Resources: the default model and its generator.
# make-phantom is built with the project; its output (models/phantom-head.ply and
# models/phantom-left-cheek.mrk.json) is checked in. `ninja phantom-models` regenerates it.
add_executable(make-phantom tools/make_phantom.cpp)
target_link_libraries(make-phantom PRIVATE planner_common planner_io)
target_compile_options(make-phantom PRIVATE ${PLANNER_WARNINGS})

add_custom_target(phantom-models
  COMMAND make-phantom ${CMAKE_CURRENT_SOURCE_DIR}/models
  COMMENT "Regenerating resources/models/phantom-head.ply and phantom-left-cheek.mrk.json"
  VERBATIM)

install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/surgery-planner/models
        COMPONENT runtime FILES_MATCHING PATTERN "*.ply" PATTERN "*.mrk.json" PATTERN "README.md")

if(PLANNER_BUILD_TESTS)
  add_test(NAME phantom_models_up_to_date
    COMMAND ${CMAKE_COMMAND} -DGENERATOR=$<TARGET_FILE:make-phantom>
            -DMODELS=${CMAKE_CURRENT_SOURCE_DIR}/models -DWORK=${CMAKE_CURRENT_BINARY_DIR}/phantom-check
            -P ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_phantom_up_to_date.cmake)
endif()
