visguide_add_test(ScaledGraspTest SOURCES ScaledGraspTest.cpp LIBS visguide::picking visguide::cell LABELS picking)
