# hisnet_support: file safety shared by every layer that writes files (no GiNaC, no Eigen, no
# other hisnet library): unpredictable temporary names opened O_CREAT|O_EXCL|O_NOFOLLOW in the
# target's folder, atomic replacement, private folders, and the output folder's lock; also
# running a program without a shell and a thread's CPU clock.
add_library(hisnet_support safe_file.cpp folder_lock.cpp run_program.cpp cpu_time.cpp)
target_include_directories(hisnet_support PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_compile_features(hisnet_support PUBLIC cxx_std_20)
hisnet_set_warnings(hisnet_support)
