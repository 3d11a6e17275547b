# texplore_add_plugin(NAME SOURCES src... [LIBRARIES lib...] [OUTPUT_DIRECTORY dir]
#                     [ID_PREFIX com.example] [FIXTURE])
# (FIXTURE, in the texplore tree only: a test plugin, not installed and not
# part of the built-in set.)
#
# Builds a texplore plugin library `tx_<NAME>.so`:
#  - linked with -Wl,-z,defs, so an unresolved symbol fails the build, not
#    the load;
#  - exporting only texplore_plugin_entry (a version script), with hidden
#    visibility for everything else;
#  - against the SDK headers only;
#  - with ID_PREFIX (or the variable TEXPLORE_PLUGIN_ID_PREFIX), each plugin
#    without an explicit Info::id gets the stable id <prefix>.<kind>.<name>.
set(_TEXPLORE_SDK_CMAKE_DIR ${CMAKE_CURRENT_LIST_DIR})

function(texplore_add_plugin NAME)
  cmake_parse_arguments(ARG "FIXTURE" "OUTPUT_DIRECTORY;ID_PREFIX" "SOURCES;LIBRARIES" ${ARGN})
  if(NOT ARG_SOURCES)
    message(FATAL_ERROR "texplore_add_plugin(${NAME}): no SOURCES given")
  endif()
  add_library(${NAME} MODULE ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE TexploreSDK::sdk ${ARG_LIBRARIES})
  if(NOT ARG_ID_PREFIX AND DEFINED TEXPLORE_PLUGIN_ID_PREFIX)
    set(ARG_ID_PREFIX ${TEXPLORE_PLUGIN_ID_PREFIX})
  endif()
  if(ARG_ID_PREFIX)
    target_compile_definitions(${NAME} PRIVATE TEXPLORE_PLUGIN_ID_PREFIX="${ARG_ID_PREFIX}")
  endif()
  if(TARGET texplore_warnings)
    target_link_libraries(${NAME} PRIVATE texplore_warnings)
  endif()
  set_target_properties(${NAME} PROPERTIES
    PREFIX "" OUTPUT_NAME "tx_${NAME}" SUFFIX ".so"
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${NAME} PRIVATE "LINKER:-z,defs"
    "LINKER:--version-script=${_TEXPLORE_SDK_CMAKE_DIR}/texplore_plugin.map")
  if(ARG_OUTPUT_DIRECTORY)
    set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${ARG_OUTPUT_DIRECTORY})
  elseif(DEFINED TEXPLORE_PLUGIN_OUTPUT_DIR)
    set_target_properties(${NAME} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${TEXPLORE_PLUGIN_OUTPUT_DIR})
  endif()
  # In the texplore source tree: part of the built-in plugin set.
  if(TARGET texplore_all_plugins AND NOT ARG_FIXTURE)
    add_dependencies(texplore_all_plugins ${NAME})
    # Always <prefix>/lib/texplore/plugins: the host looks there, next to bin/.
    install(TARGETS ${NAME} LIBRARY DESTINATION lib/texplore/plugins)
  endif()
endfunction()

