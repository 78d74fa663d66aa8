twh_add_test(test_atomic_kill SOURCES test_atomic_kill.cpp LIBS twh_io twh_annotations)
