visguide_add_test(CellGeometryTest SOURCES CellGeometryTest.cpp LIBS visguide::cell LABELS cell)
visguide_add_test(PickingTest SOURCES PickingTest.cpp LIBS visguide::cell LABELS cell)
visguide_add_test(CellRunTest SOURCES CellRunTest.cpp LIBS visguide::cell visguide::store LABELS cell)
visguide_add_test(ClearGripWindowTest SOURCES ClearGripWindowTest.cpp LIBS visguide::cell LABELS cell)
