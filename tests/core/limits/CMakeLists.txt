visguide_add_test(TextInputTest SOURCES TextInputTest.cpp LIBS visguide::limits LABELS limits)
visguide_add_test(YamlSubsetTest SOURCES YamlSubsetTest.cpp LIBS visguide::limits LABELS limits)
