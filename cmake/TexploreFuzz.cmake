# TEXPLORE_FUZZ: decides whether the libFuzzer targets can be built (clang
# with its libFuzzer runtime) and, if so, instruments everything this build
# compiles for them: coverage for libFuzzer (-fsanitize=fuzzer-no-link),
# AddressSanitizer and UndefinedBehaviorSanitizer. Sets TEXPLORE_FUZZ_ENABLED.
set(TEXPLORE_FUZZ_ENABLED OFF)
if(TEXPLORE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(STATUS "texplore: fuzz targets skipped: TEXPLORE_FUZZ needs clang, the C++ compiler is "
                   "${CMAKE_CXX_COMPILER_ID} (configure a build directory with CC=clang CXX=clang++)")
  else()
    include(CheckCXXSourceCompiles)
    set(CMAKE_REQUIRED_LINK_OPTIONS -fsanitize=fuzzer,address,undefined)
    set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer,address,undefined)
    check_cxx_source_compiles([[
      #include <cstddef>
      #include <cstdint>
      extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t) { return 0; }
    ]] TEXPLORE_HAVE_LIBFUZZER)
    unset(CMAKE_REQUIRED_LINK_OPTIONS)
    unset(CMAKE_REQUIRED_FLAGS)
    if(TEXPLORE_HAVE_LIBFUZZER)
      set(TEXPLORE_FUZZ_ENABLED ON)
      message(STATUS "texplore: building the fuzz targets (clang ${CMAKE_CXX_COMPILER_VERSION}, libFuzzer, ASan+UBSan)")
      add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                          -fno-sanitize-recover=all)
      add_link_options(-fsanitize=address,undefined)
    else()
      message(STATUS "texplore: fuzz targets skipped: clang cannot link -fsanitize=fuzzer "
                     "(install libFuzzer: Debian's libclang-rt-14-dev)")
    endif()
  endif()
endif()
