# Tests of support/ (file safety: temporary files, atomic replacement, private folders, the
# output folder's lock). The headers beside this file are helpers of the other test folders.
hisnet_add_test(NAME support_unit_tests LABEL unit
  SOURCES safe_file_test.cpp folder_lock_test.cpp
  LIBS hisnet_support)
