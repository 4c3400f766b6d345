# hisnet_codegen: GiNaC expressions -> straight-line IR -> C++ evaluator sources.
# With symbolic/, the only library allowed to link GiNaC.
if(NOT HISNET_BUILD_SYMBOLIC)
  return()
endif()

add_library(hisnet_codegen
  cpp_printer.cpp
  emitter.cpp
  file_writer.cpp
  float_format.cpp
  horner.cpp
  ir.cpp
  ir_builder.cpp
  spec_hash.cpp
)
target_include_directories(hisnet_codegen PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hisnet_codegen PUBLIC PkgConfig::GINAC PRIVATE fmt::fmt hisnet_support)
target_compile_features(hisnet_codegen PUBLIC cxx_std_20)
hisnet_set_warnings(hisnet_codegen)
