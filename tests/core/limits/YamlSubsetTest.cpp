// limits/YamlSubset: the YAML a calibration or lens file may hold before OpenCV's reader sees it
// (issue 12: OpenCV 4.6's YAML reader hangs or overflows its stack on malformed texts the fuzzer
// keeps finding, so the subset is a list of what is allowed, not of what is known to be bad).
#include <QtTest>

#include "limits/TextInput.h"
#include "limits/YamlSubset.h"

using namespace visguide;

namespace {

// What OpenCV's FileStorage writes for a calibration with a lens (shortened).
const char* kWritten =
    "%YAML:1.0\n"
    "---\n"
    "# VisGuide camera-robot calibration, the paper's to.cam[cam]. 100% # in a comment\n"
    "camera_name: cam1\n"
    "model: affine\n"
    "table_z: 0.\n"
    "H_base_px: !!opencv-matrix\n"
    "   rows: 3\n"
    "   cols: 3\n"
    "   dt: d\n"
    "   data: [ 6.8098342636310749e-01, -1.7288932218611720e-05,\n"
    "       4.2854537308176236e+02, 0., 0., 1., .Inf, -.Inf, .Nan ]\n"
    "residuals_mm: []\n"
    "lens:\n"
    "   image_width: 64\n"
    "   camera_matrix: !!opencv-matrix\n"
    "      rows: 1\n"
    "      dt: d\n"
    "      data: [ 60. ]\n"
    "   rms_px: 2.0000000000000001e-01\n"
    "calibration_time: \"Wed 08 Dec 2021 05:13:09 PM MSK\"\n"
    "info: \"a \\\"quoted\\\" name, a\\\\b: é\" # comment\n"
    "images:\n"
    "  - left01.jpg\n"
    "  - \"1x.png\"\n"
    "  - [ 1, 2 ]\n"
    "mm_per_px: 6.8456928739195344e-01\n";

std::string refusal(const std::string& text) {
    try {
        requireOpenCvYamlSubset(text, "calibration file 'c.yml'");
    } catch (const InputLimitError& e) {
        return e.what();
    }
    return {};
}

}  // namespace

class YamlSubsetTest : public QObject {
    Q_OBJECT

  private slots:
    void whatFileStorageWrites_isAccepted() {
        QCOMPARE(QString::fromStdString(refusal(kWritten)), QString());
        QCOMPARE(QString::fromStdString(refusal("a: 1")), QString());  // no header, no newline
        QCOMPARE(QString::fromStdString(refusal("%YAML 1.0\r\na: 1\r\n")), QString());
    }

    void outsideTheSubset_isRefusedWithTheLineAndWhy_data() {
        QTest::addColumn<QString>("text");
        QTest::addColumn<QString>("message");
        // The two texts fuzz_calibration_yaml found that make OpenCV 4.6 loop forever.
        QTest::newRow("hang: directive inside a line")
            << "%YAML:1.0\na: 1 %YAML:1.0\n"
            << "line 2: holds '%' outside the %YAML header and comments";
        QTest::newRow("hang: indented top level, then a bare number")
            << "%YAML:1.0\n s: 8\n00e-\n "
            << "line 2: indented deeper than its level, under a value that has no children";
        QTest::newRow("dedent to no level") << "a:\n    b: 1\n  c: 2\n"
                                            << "line 3: its indentation matches no enclosing level";
        QTest::newRow("bare word line")
            << "a: 1\n00e-\n"
            << "line 2: '00e-' is not 'key: value' (a key starts with a letter or '_')";
        QTest::newRow("bad number")
            << "a: 01e-\n"
            << "line 1: '01e-' is not a number, a plain word or a double-quoted string";
        QTest::newRow("key without space") << "a:1\n"
                                           << "line 1: 'a:1' is not 'key: value'";
        QTest::newRow("key with no value")
            << "a:\nb: 1\n"
            << "line 2: key 'a' has no value (its entries or items go deeper)";
        QTest::newRow("text ends before a value") << "a: 1\nm: !!opencv-matrix\n"
                                                  << "line 2: the text ends before key 'm''s value";
        QTest::newRow("unclosed flow")
            << "a: [ 1, 2,\n   3\n"
            << "line 2: the text ends inside a flow sequence '[' not closed";
        QTest::newRow("flow continuation not indented")
            << "a: [ 1,\nb: 2 ]\n"
            << "line 2: a flow sequence's next line must be indented deeper than its key";
        QTest::newRow("items without comma")
            << "a: [ 1 2 ]\n"
            << "line 1: '1 2' is not a number, a plain word or a double-quoted string";
        QTest::newRow("items across lines without comma")
            << "a: [ 1\n   2 ]\n"
            << "line 2: a flow sequence's items must be separated by ','";
        QTest::newRow("empty item") << "a: [ 1,, 2 ]\n"
                                    << "line 1: a flow sequence holds an empty item";
        QTest::newRow("nested flow") << "a: [ [ 1 ] ]\n"
                                     << "line 1: a flow sequence holds a nested '[' or '{'";
        QTest::newRow("text after ]") << "a: [ 1 ] x\n"
                                      << "line 1: text follows the ']' that closes a flow sequence";
        QTest::newRow("flow map") << "a: { b: 1 }\n"
                                  << "line 1: holds a flow map '{', which VisGuide does not read";
        QTest::newRow("tab") << "a:\n\tb: 1\n"
                             << "line 2: holds a tab (YAML indents with spaces)";
        QTest::newRow("control character")
            << QString("a: 1\x01\n") << "line 1: holds a control character";
        QTest::newRow("unclosed quote") << "a: \"b\n"
                                        << "line 1: '\"b' is not one closed double-quoted string";
        QTest::newRow("bad escape") << "a: \"b\\q\"\n"
                                    << "line 1: '\"b\\q\"' is not one closed double-quoted string";
        QTest::newRow("mixed block")
            << "a:\n  - 1\n  b: 2\n"
            << "line 3: mixes '- ' items and 'key: value' entries in one block";
        QTest::newRow("sequence of maps")
            << "a:\n  - b: 1\n"
            << "line 2: 'b: 1' is not a number, a plain word or a double-quoted string";
        QTest::newRow("items not deeper than their key")
            << "a:\n- 1\n"
            << "line 2: key 'a' has no value (its entries or items go deeper)";
        QTest::newRow("empty item line") << "a:\n  -\n"
                                         << "line 2: a '- ' item has no value";
        QTest::newRow("anchor")
            << "a: &x 1\n"
            << "line 1: '&x 1' is not a number, a plain word or a double-quoted string";
        QTest::newRow("other tag")
            << "a: !!binary x\n"
            << "line 1: '!!binary x' is not a number, a plain word or a double-quoted string";
        QTest::newRow("bad header") << "%YAML:2.0\na: 1\n"
                                    << "line 1: the header is not '%YAML:1.0'";
        QTest::newRow("second document")
            << "a: 1\n---\nb: 2\n"
            << "line 2: '---' is not 'key: value' (a key starts with a letter or '_')";
        QTest::newRow("UTF-8 outside quotes")
            << QString::fromUtf8("a: \xc3\xa9\n")
            << "line 1: holds a non-ASCII byte outside a quoted string";
    }
    void outsideTheSubset_isRefusedWithTheLineAndWhy() {
        QFETCH(QString, text);
        QFETCH(QString, message);
        QCOMPARE(QString::fromStdString(refusal(text.toStdString())),
                 "calibration file 'c.yml': " + message);
    }

    void nesting_isCountedAndLimited() {
        std::string deep;
        for (int i = 0; i < 64; ++i) deep += std::string(2 * i, ' ') + "k:\n";
        deep += std::string(128, ' ') + "v: 1\n";
        QCOMPARE(QString::fromStdString(refusal(deep)),
                 QString("calibration file 'c.yml': line 65: nests 65 levels deep, more than the "
                         "limit of 64"));
        requireOpenCvYamlSubset(deep, "x", 65);  // accepted under a higher limit
        std::string shallow;
        for (int i = 0; i < 62; ++i) shallow += std::string(2 * i, ' ') + "k:\n";
        shallow += std::string(124, ' ') + "v: [ 1 ]\n";  // 63 maps and the flow: at the limit
        QCOMPARE(QString::fromStdString(refusal(shallow)), QString());
    }

    void longValue_isShortenedInTheMessage() {
        const std::string message = refusal("a: 1" + std::string(100, '?') + "\n");
        QVERIFY2(message.size() < 150, message.c_str());
        QVERIFY(message.find("...'") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(YamlSubsetTest)
#include "YamlSubsetTest.moc"
