# gravcomp::identification against truth models it was not told.
gravcomp_add_test(test_identification SOURCES identification_test.cpp LIBS gravcomp::identification)
gravcomp_add_test(test_identification_allocation SOURCES add_hold_allocation_test.cpp
  LIBS gravcomp::identification gravcomp_allocation_counter)
