add_library(texplore_core STATIC
  src/param_tree.cpp
  src/runtime.cpp
  src/config.cpp
  src/compose.cpp
  src/runner.cpp
  src/sequential_architecture.cpp
  src/rtmba_architecture.cpp
  src/results.cpp
  src/sweep.cpp
  src/progress.cpp
  src/experiment.cpp
  src/result_folder.cpp
  src/plot.cpp
  src/summarize.cpp
  src/mpi.cpp
)
add_library(TexploreSDK::core ALIAS texplore_core)
target_include_directories(texplore_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(texplore_core PRIVATE BOOST_DLL_USE_STD_FS)
target_link_libraries(texplore_core
  PUBLIC texplore_sdk yaml-cpp TBB::tbb Threads::Threads
  PRIVATE $<BUILD_INTERFACE:texplore_warnings> ${CMAKE_DL_LIBS})
set_target_properties(texplore_core PROPERTIES EXPORT_NAME core)
install(TARGETS texplore_core EXPORT TexploreSDKTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY include/texplore DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Experiments at scale: `texplore sweep` distributes trials over MPI ranks
# when OpenMPI (or another MPI) is installed; without it the same commands run
# on one machine. MPI is linked only into the build tree's programs and, for an
# installed core, by its library files (no find_package(MPI) needed there).
find_package(MPI COMPONENTS C QUIET)
if(MPI_C_FOUND)
  message(STATUS "texplore: MPI found (${MPI_C_LIBRARIES}): 'texplore sweep' can run under mpirun")
  target_compile_definitions(texplore_core PRIVATE TEXPLORE_WITH_MPI)
  target_link_libraries(texplore_core PRIVATE $<BUILD_INTERFACE:MPI::MPI_C>)
  foreach(lib IN LISTS MPI_C_LIBRARIES)
    set_property(TARGET texplore_core APPEND PROPERTY INTERFACE_LINK_LIBRARIES "$<INSTALL_INTERFACE:${lib}>")
  endforeach()
else()
  message(STATUS "texplore: MPI not found: 'texplore sweep' runs on one machine only")
endif()
set(TEXPLORE_WITH_MPI ${MPI_C_FOUND} CACHE INTERNAL "texplore_core was built with MPI")
# `texplore reproduce` finds the book's experiments in the source tree too.
target_compile_definitions(texplore_core PRIVATE
  TEXPLORE_SOURCE_BOOK_DIR="${PROJECT_SOURCE_DIR}/experiments/book")
install(DIRECTORY ${PROJECT_SOURCE_DIR}/experiments/book
  DESTINATION ${CMAKE_INSTALL_DATADIR}/texplore/experiments OPTIONAL)
