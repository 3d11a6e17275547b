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


# texplore_add_package(NAME VERSION v [DESCRIPTION text] PLUGINS target...
#                      [EXPERIMENTS file...] [DOCS file...] [DESTINATION dir])
#
# Makes a drop-in package of the given plugin targets (texplore_add_plugin),
# experiment files and docs: a folder holding texplore-package.yaml (name,
# version, description), plugins/, experiments/ and docs/.
#  - In the build tree at ${CMAKE_BINARY_DIR}/texplore-packages/<NAME>: put
#    ${CMAKE_BINARY_DIR}/texplore-packages on TEXPLORE_PLUGIN_PATH to use the
#    package without installing it.
#  - Installed to <prefix>/<DESTINATION>/<NAME>, DESTINATION defaulting to
#    lib/texplore/packages: the host searches <its prefix>/lib/texplore/packages,
#    so a package installed into the host's prefix needs nothing more; for
#    another prefix, add <prefix>/lib/texplore/packages to TEXPLORE_PLUGIN_PATH.
# The host lists the plugins with their package (`texplore plugins`) and the
# experiment files among `texplore reproduce --list` as <NAME>/<file stem>.
function(texplore_add_package NAME)
  cmake_parse_arguments(ARG "" "VERSION;DESCRIPTION;DESTINATION" "PLUGINS;EXPERIMENTS;DOCS" ${ARGN})
  if(NOT NAME MATCHES "^[A-Za-z0-9_.-]+$")
    message(FATAL_ERROR "texplore_add_package(${NAME}): a package name is letters, digits, '_', '-' and '.'")
  endif()
  if(NOT ARG_VERSION)
    message(FATAL_ERROR "texplore_add_package(${NAME}): no VERSION given")
  endif()
  if(NOT ARG_PLUGINS)
    message(FATAL_ERROR "texplore_add_package(${NAME}): no PLUGINS given")
  endif()
  if(NOT ARG_DESTINATION)
    set(ARG_DESTINATION lib/texplore/packages)
  endif()
  set(root ${CMAKE_BINARY_DIR}/texplore-packages/${NAME})
  set(dest ${ARG_DESTINATION}/${NAME})
  string(REPLACE "\\" "\\\\" description "${ARG_DESCRIPTION}")
  string(REPLACE "\"" "\\\"" description "${description}")
  file(WRITE ${root}/texplore-package.yaml
    "# Written by texplore_add_package: the package's manifest.\n"
    "name: ${NAME}\nversion: \"${ARG_VERSION}\"\ndescription: \"${description}\"\n")
  install(FILES ${root}/texplore-package.yaml DESTINATION ${dest})
  foreach(target ${ARG_PLUGINS})
    if(NOT TARGET ${target})
      message(FATAL_ERROR "texplore_add_package(${NAME}): '${target}' is not a target (texplore_add_plugin)")
    endif()
    set_target_properties(${target} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${root}/plugins)
    install(TARGETS ${target} LIBRARY DESTINATION ${dest}/plugins)
  endforeach()
  foreach(kind EXPERIMENTS DOCS)
    string(TOLOWER ${kind} folder)
    foreach(f ${ARG_${kind}})
      get_filename_component(abs ${f} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
      get_filename_component(base ${f} NAME)
      configure_file(${abs} ${root}/${folder}/${base} COPYONLY)
      install(FILES ${abs} DESTINATION ${dest}/${folder})
    endforeach()
  endforeach()
endfunction()
