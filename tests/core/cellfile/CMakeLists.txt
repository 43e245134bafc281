visguide_add_test(CellFileTest SOURCES CellFileTest.cpp LIBS visguide::cellfile LABELS cellfile)
