yuz_add_test(accel SOURCES accel_test.cpp DEPS yuz::accel)
