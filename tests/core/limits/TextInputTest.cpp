// limits/TextInput: bounded reading and the raw-text nesting checks every reader runs before its
// parser (issue 12: deeply nested JSON and YAML overflowed the stack, /dev/zero was read forever).
#include <QtTest>
#include <fstream>

#include "limits/TextInput.h"

using namespace visguide;

class TextInputTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    std::string write(const QString& name, const std::string& text) {
        const std::string path = dir_.filePath(name).toStdString();
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

  private slots:
    void jsonNestingDepth_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<int>("depth");
        QTest::newRow("scalar") << "42" << 0;
        QTest::newRow("flat object") << "{\"a\": 1, \"b\": [1, 2]}" << 2;
        QTest::newRow("brackets in strings do not count") << "{\"a\": \"[[[{{{\"}" << 1;
        QTest::newRow("escaped quote stays in the string") << "[\"\\\"[[[[\", [1]]" << 2;
        QTest::newRow("unbalanced closers ignored") << "]]]}}[1]" << 1;
        QTest::newRow("deep") << QString(1000, '[') + QString(1000, ']') << 1000;
    }
    void jsonNestingDepth() {
        QFETCH(QString, text);
        QFETCH(int, depth);
        QCOMPARE(visguide::jsonNestingDepth(text.toStdString()), depth);
    }

    void requireNesting_overTheLimit_namesTheFileAndTheDepth() {
        const std::string deep(100000, '[');
        try {
            requireJsonNesting(deep, "scene 'x.json'");
            QFAIL("not refused");
        } catch (const InputLimitError& e) {
            QCOMPARE(
                QString(e.what()),
                QString("scene 'x.json': nests 100000 levels deep, more than the limit of 64"));
        }
        requireJsonNesting(std::string(64, '['), "ok");  // at the limit: accepted
    }

    void readTextFileBounded_readsWholeFilesAndRefusesLongerOnes() {
        const std::string text = "u,v,x,y\n1,2,3,4\n";
        QCOMPARE(readTextFileBounded(write("a.csv", text), "a"), text);
        QCOMPARE(readTextFileBounded(write("b.csv", std::string(100, 'x')), "b", 100).size(),
                 std::size_t(100));
        QVERIFY_EXCEPTION_THROWN(
            readTextFileBounded(write("c.csv", std::string(101, 'x')), "c", 100), InputLimitError);
        QVERIFY_EXCEPTION_THROWN(readTextFileBounded(dir_.path().toStdString(), "dir"),
                                 InputLimitError);
        QVERIFY_EXCEPTION_THROWN(readTextFileBounded(dir_.filePath("none").toStdString(), "none"),
                                 InputLimitError);
    }

    void readTextFileBounded_devZero_isRefusedNotReadForever_issue12() {
        // A character device never ends: the read stops at the limit (1 MiB here).
        try {
            readTextFileBounded("/dev/zero", "pairs file '/dev/zero'", 1u << 20);
            QFAIL("not refused");
        } catch (const InputLimitError& e) {
            QVERIFY2(QString(e.what()).contains("larger than the limit"), e.what());
        }
    }
};

QTEST_GUILESS_MAIN(TextInputTest)
#include "TextInputTest.moc"
