# hisnet_jit: compile generated evaluator sources with the system compiler, cache them by content
# hash and dlopen them. No GiNaC: runtime/ builds without it.
if(NOT TARGET hisnet_support)
  add_subdirectory(${PROJECT_SOURCE_DIR}/support ${CMAKE_BINARY_DIR}/support)
endif()
add_library(hisnet_jit
  cache_lock.cpp
  compiled_library.cpp
  library_check.cpp
  process.cpp
  sha256.cpp
  status.cpp
)
target_include_directories(hisnet_jit PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}> $<INSTALL_INTERFACE:include>)
target_link_libraries(hisnet_jit PUBLIC ${CMAKE_DL_LIBS} Threads::Threads PRIVATE hisnet_support)
target_compile_features(hisnet_jit PUBLIC cxx_std_20)
hisnet_set_warnings(hisnet_jit)
