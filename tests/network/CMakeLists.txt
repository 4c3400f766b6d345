hisnet_add_test(NAME network_tests LABEL unit
  SOURCES sp_network_test.cpp netlist_test.cpp element_test.cpp errors_test.cpp
    hostile_input_test.cpp printable_text_test.cpp
  LIBS hisnet_network)
