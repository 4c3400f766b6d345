# Tests of support/ (file safety: temporary files, atomic replacement, private folders, the
# output folder's lock). The headers beside this file are helpers of the other test folders.
hisnet_add_test(NAME support_unit_tests LABEL unit
  SOURCES safe_file_test.cpp folder_lock_test.cpp
  LIBS hisnet_support)

# The independent Laplace-domain solve of the half-car coupled to a numeric netlist (issue 13),
# a helper of the port-operator tests; it links hisnet_runtime for VehicleParameters only.
add_library(hisnet_test_laplace STATIC laplace_half_car.cpp)
target_include_directories(hisnet_test_laplace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(hisnet_test_laplace PUBLIC hisnet_runtime Eigen3::Eigen)
hisnet_set_warnings(hisnet_test_laplace)
