visguide_add_test(ScaledGraspTest SOURCES ScaledGraspTest.cpp LIBS visguide::picking visguide::cell LABELS picking)
visguide_add_test(PickPlannerTest SOURCES PickPlannerTest.cpp LIBS visguide::picking visguide::cell LABELS picking)
visguide_add_test(GripTeacherTest SOURCES GripTeacherTest.cpp LIBS visguide::picking visguide::cell LABELS picking)
visguide_add_test(ClearGripWindowTest SOURCES ClearGripWindowTest.cpp LIBS visguide::picking visguide::cell LABELS picking)
