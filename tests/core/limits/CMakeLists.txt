visguide_add_test(TextInputTest SOURCES TextInputTest.cpp LIBS visguide::limits LABELS limits)
