// `visguide serve` (issue 14), the real executable on a free local port (--port 0), driven by
// the project's client (app/server/VisionClient) on the sample cell's database: locate replies
// carry exactly the fields of `locate --json`; grab, next_pick (JSON and text), reload, status;
// "reach": false; the belt reference; images sent as bytes ("image_bytes") and their refusals;
// errors (unknown cmd, bad JSON, missing image, oversized line, tokens); four clients at once;
// clients that vanish mid-line or mid-request; the idle timeout; SIGTERM; bad startup arguments.
#include <signal.h>

#include <QProcess>
#include <QRegularExpression>
#include <atomic>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>
#include <thread>

#include "CliRunner.h"
#include "ServerProcess.h"
#include "limits/InputLimits.h"
#include "server/ServerProtocol.h"
#include "server/VisionClient.h"

using nlohmann::json;
using visguide::server::VisionClient;
using visguide::server::VisionClientError;

namespace {

// The reply's locate --json fields: without the server's own ("ok", "frame", "id") and the
// time, which differs from run to run.
json locateFields(json doc) {
    for (const char* k : {"ok", "frame", "id", "time_ms"}) doc.erase(k);
    return doc;
}

}  // namespace

class ServeCommandTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString cal_, db_, frames_;
    QStringList images_;             // rendered run scenes, in name order
    std::map<QString, json> truth_;  // image -> its `locate --json` document
    std::unique_ptr<Server> server_;

    QStringList baseArgs() const {
        return {"--db", db_, "--calib", cal_, "--port", "0", "--source", "folder:" + frames_};
    }

    void connectClient(VisionClient& c) { c.connectTo(server_->address); }

  private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        // The sample cell's database (samples/build-sample-cell.sh builds it; a copy, so that
        // nothing here touches the sample) and its calibration from the sample pairs.
        db_ = dir_.filePath("models.db");
        QVERIFY(QFile::copy(samplesCell() + "/models.db", db_));
        cal_ = dir_.filePath("cal.yml");
        {
            CliRun r;
            const QStringList a{"calibrate", "--pairs", samplesCell() + "/calib_pairs.csv", "--out",
                                cal_};
            VG_OK(r, a);
        }
        frames_ = dir_.filePath("frames");
        QVERIFY(QDir().mkpath(frames_));
        for (const char* scene : {"run_01", "run_02_touching", "run_03_distractors"}) {
            const QString image = frames_ + "/" + scene + ".png";
            CliRun r;
            const QStringList a{"render", "--scene", samplesCell() + "/" + scene + ".json", "--out",
                                image};
            VG_OK(r, a);
            images_ << image;
            const QStringList l{"locate", "--json", "--db", db_, "--calib", cal_, "--image", image};
            VG_OK(r, l);
            truth_[image] = json::parse(r.out.toStdString());
        }
        QString why;
        server_ = startServer(baseArgs(), &why);
        QVERIFY2(server_, qPrintable(why));
    }

    void listening_isOnTheLoopbackByDefault() {
        QVERIFY2(QString::fromStdString(server_->address).startsWith("127.0.0.1:"),
                 server_->address.c_str());
    }

    void locate_repliesCarryTheFieldsOfLocateJson() {
        VisionClient c;
        connectClient(c);
        int picks = 0;
        for (const QString& image : images_) {
            const json reply = c.call({{"cmd", "locate"}, {"image", image.toStdString()}});
            QVERIFY2(reply.value("ok", false), reply.dump().c_str());
            QVERIFY(reply.contains("time_ms"));
            const json expected = locateFields(truth_[image]);
            QVERIFY2(!expected["instances"].empty(), qPrintable(image));
            QVERIFY2(locateFields(reply) == expected,
                     qPrintable("server: " + QString::fromStdString(locateFields(reply).dump()) +
                                "\nlocate --json: " + QString::fromStdString(expected.dump())));
            for (const json& i : reply["instances"]) picks += i["pick"].is_object();
        }
        QVERIFY(picks > 0);
    }

    // An image sent with the request ("image_bytes": N, then the file's N bytes) is located as
    // the file itself, PNG or PGM; the reply names it "image_bytes".
    void locate_imageBytes_equalsLocateOfTheFile() {
        VisionClient c;
        connectClient(c);
        for (const QString& image : images_) {
            QFile file(image);
            QVERIFY(file.open(QIODevice::ReadOnly));
            const std::string png = file.readAll().toStdString();
            std::vector<uchar> pgm;
            QVERIFY(
                cv::imencode(".pgm", cv::imread(image.toStdString(), cv::IMREAD_GRAYSCALE), pgm));
            json expected = locateFields(truth_[image]);
            expected.erase("image");
            for (const std::string& bytes : {png, std::string(pgm.begin(), pgm.end())}) {
                json reply = c.callWithImage({{"cmd", "locate"}, {"id", 7}}, bytes);
                QVERIFY2(reply.value("ok", false), reply.dump().c_str());
                QCOMPARE(reply["id"], json(7));
                QCOMPARE(reply["image"], json("image_bytes"));
                reply = locateFields(reply);
                reply.erase("image");
                QVERIFY2(reply == expected, reply.dump().c_str());
            }
        }
    }

    // Image bytes that are not an image, too many of them, or a count that is not one: an error
    // reply, the declared bytes skipped, and the next request on the line is served.
    void imageBytes_badOnes_areRefusedAndTheConnectionStaysUsable_data() {
        QTest::addColumn<QByteArray>("request");
        QTest::addColumn<QString>("error");
        QTest::newRow("not an image") << QByteArray(
                                             "{\"cmd\":\"locate\",\"image_bytes\":12}\n"
                                             "not an image")
                                      << "does not decode";
        QTest::newRow("an empty count") << QByteArray("{\"cmd\":\"locate\",\"image_bytes\":0}\n")
                                        << "\"image_bytes\" must be the byte count";
        QTest::newRow("a negative count")
            << QByteArray("{\"cmd\":\"locate\",\"image_bytes\":-5}\n") << "must be the byte count";
        QTest::newRow("a text count") << QByteArray("{\"cmd\":\"locate\",\"image_bytes\":\"12\"}\n")
                                      << "must be the byte count";
        QTest::newRow("over the limit")
            << QByteArray("{\"cmd\":\"locate\",\"image_bytes\":" +
                          QByteArray::number(qint64(visguide::limits::kMaxRequestImageBytes) + 1) +
                          "}\n") +
                   QByteArray(int(visguide::limits::kMaxRequestImageBytes) + 1, 'x')
            << "is over the limit of 67108864 bytes";
        QTest::newRow("a file and bytes")
            << QByteArray("{\"cmd\":\"locate\",\"image\":\"a.png\",\"image_bytes\":3}\nabc")
            << "not both";
        QTest::newRow("image_data from the client")
            << QByteArray("{\"cmd\":\"locate\",\"image_data\":\"abc\"}\n") << "not a request field";
    }

    void imageBytes_badOnes_areRefusedAndTheConnectionStaysUsable() {
        QFETCH(QByteArray, request);
        QFETCH(QString, error);
        VisionClient c;
        connectClient(c);
        c.sendRaw(request, 30000);
        const json reply = json::parse(c.readLine());
        QVERIFY2(!reply.value("ok", true), reply.dump().c_str());
        QVERIFY2(QString::fromStdString(reply["error"]).contains(error), reply.dump().c_str());
        const json status = c.call({{"cmd", "status"}, {"id", 43}});
        QVERIFY2(status.value("ok", false), status.dump().c_str());
        QCOMPARE(status["id"].get<int>(), 43);
    }

    // "reach": false (run --server): the client judges reach later; the grip decision is
    // otherwise the same.
    void locate_reachFalse_leavesReachToTheClient() {
        VisionClient c;
        connectClient(c);
        for (const QString& image : images_) {
            const json reply =
                c.call({{"cmd", "locate"}, {"image", image.toStdString()}, {"reach", false}});
            QVERIFY2(reply.value("ok", false), reply.dump().c_str());
            QCOMPARE(reply["reach_checked"], json(false));
            const json& expected = truth_[image]["instances"];
            QCOMPARE(reply["instances"].size(), expected.size());
            for (size_t i = 0; i < expected.size(); ++i) {
                const json& got = reply["instances"][i];
                QCOMPARE(got["u"], expected[i]["u"]);
                bool all_reachable = true;
                for (const json& g : expected[i]["grips"]) all_reachable &= g["reachable"] == true;
                for (const json& g : got["grips"]) QCOMPARE(g["reachable"], json(true));
                // The sample scenes' grips are all reachable: the same choice either way.
                QVERIFY(all_reachable);
                QCOMPARE(got["grip"], expected[i]["grip"]);
            }
        }
        const json bad =
            c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}, {"reach", "no"}});
        QVERIFY2(!bad.value("ok", true) && QString::fromStdString(bad["error"]).contains("reach"),
                 bad.dump().c_str());
    }

    // {"cmd": "reference"}: the empty belt as the segmenter's reference, checked against every
    // image's size, reported by status, dropped without "image".
    void reference_isUsedChecked_andDropped() {
        QString why;
        const auto s = startServer({"--db", db_, "--calib", cal_, "--port", "0"}, &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        const QString small = dir_.filePath("small_belt.png");
        QVERIFY(cv::imwrite(small.toStdString(), cv::Mat(64, 64, CV_8U, cv::Scalar(200))));
        json r = c.call({{"cmd", "reference"}, {"image", small.toStdString()}});
        QVERIFY2(r.value("ok", false), r.dump().c_str());
        QCOMPARE(r["width"], json(64));
        QCOMPARE(c.call({{"cmd", "status"}})["reference"], json(small.toStdString()));
        r = c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}});
        QVERIFY2(
            !r.value("ok", true) && QString::fromStdString(r["error"]).contains("belt reference"),
            r.dump().c_str());
        const json missing = c.call({{"cmd", "reference"}, {"image", "/no/such/belt.png"}});
        QVERIFY(!missing.value("ok", true));
        r = c.call({{"cmd", "reference"}});
        QVERIFY2(r.value("ok", false) && r["reference"].is_null(), r.dump().c_str());
        QVERIFY(c.call({{"cmd", "status"}})["reference"].is_null());
        r = c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}});
        QVERIFY(locateFields(r) == locateFields(truth_[images_[0]]));
    }

    void grab_locatesTheSourceImagesInOrderAndReplays() {
        QString why;
        const auto s = startServer(baseArgs(), &why);  // its own source, from the first image
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        for (const QString& image : images_ + QStringList{images_[0]}) {  // then from the start
            const json reply = c.call({{"cmd", "grab"}});
            QVERIFY2(reply.value("ok", false), reply.dump().c_str());
            QCOMPARE(QString::fromStdString(reply["image"]), image);
            QVERIFY(locateFields(reply) == locateFields(truth_[image]));
        }
        const json status = c.call({{"cmd", "status"}});
        QCOMPARE(status["images"].get<int>(), images_.size() + 1);
    }

    void grab_fromAVideo_equalsLocateVideo_andReplays() {
        // A video file (Motion JPEG, OpenCV's own writer, as ChainLocateTest makes one).
        const QString video = dir_.filePath("run.avi");
        {
            cv::VideoWriter writer(video.toStdString(), cv::CAP_OPENCV_MJPEG,
                                   cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 5,
                                   cv::Size(1280, 1024), true);
            QVERIFY(writer.isOpened());
            for (const QString& png : {images_[0], images_[1]})
                writer.write(cv::imread(png.toStdString(), cv::IMREAD_COLOR));
        }
        CliRun r;
        const QStringList a{"locate", "--json", "--db", db_, "--calib", cal_, "--video", video};
        VG_OK(r, a);
        std::vector<json> frames;
        for (const QByteArray& l : r.out.split('\n'))
            if (!l.trimmed().isEmpty()) frames.push_back(json::parse(l.toStdString()));
        QCOMPARE(frames.size(), size_t(2));
        QString why;
        const auto s = startServer(
            {"--db", db_, "--calib", cal_, "--port", "0", "--source", "video:" + video}, &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        for (int k = 0; k < 3; ++k) {  // the third from the start again
            const json reply = c.call({{"cmd", "grab"}});
            QVERIFY2(reply.value("ok", false), reply.dump().c_str());
            QVERIFY2(locateFields(reply) == locateFields(frames[static_cast<size_t>(k % 2)]),
                     qPrintable(QString::fromStdString(reply["image"].get<std::string>())));
        }
    }

    void nextPick_givesEachClearPickOnce_inJsonAndText() {
        VisionClient c;
        connectClient(c);
        const QString image = images_[1];  // touching parts: some have no clear grip
        const json located = c.call({{"cmd", "locate"}, {"image", image.toStdString()}});
        QVERIFY(located.value("ok", false));
        std::vector<size_t> pickable;
        for (size_t i = 0; i < located["instances"].size(); ++i)
            if (located["instances"][i]["pick"].is_object()) pickable.push_back(i);
        QVERIFY(pickable.size() >= 2);
        // The first as JSON: the instance, its chosen grip and that grip's location.
        const json first = c.call({{"cmd", "next_pick"}});
        QVERIFY2(first.value("ok", false), first.dump().c_str());
        QCOMPARE(first["index"].get<size_t>(), pickable[0]);
        QVERIFY(first["instance"] == located["instances"][pickable[0]]);
        QVERIFY(first["pick"] == located["instances"][pickable[0]]["pick"]);
        QVERIFY(first["grip"] == located["instances"][pickable[0]]["grip"]);
        QCOMPARE(first["picks_left"].get<size_t>(), pickable.size() - 1);
        // The rest as text: "x y z yaw pitch roll", the same numbers.
        for (size_t k = 1; k < pickable.size(); ++k) {
            const std::array<double, 6> p = c.nextPick();
            const json& want = located["instances"][pickable[k]]["pick"];
            const char* keys[6] = {"x", "y", "z", "yaw", "pitch", "roll"};
            for (int j = 0; j < 6; ++j)
                QVERIFY2(std::abs(p[j] - want[keys[j]].get<double>()) < 1e-4,
                         qPrintable(QString("pick %1 %2").arg(k).arg(keys[j])));
        }
        const std::string none = c.callText({{"cmd", "next_pick"}});
        QVERIFY2(QString::fromStdString(none).startsWith("error no clear pick left"), none.c_str());
        QVERIFY_EXCEPTION_THROWN(c.nextPick(), VisionClientError);
        // "grab": true locates a new image first.
        const std::array<double, 6> grabbed = c.nextPick(true);
        QCOMPARE(grabbed[4], 180.0);  // a SCARA tool points down
    }

    void textMode_connectionWide() {
        VisionClient c;
        connectClient(c);
        c.sendRaw("{\"cmd\":\"mode\",\"reply\":\"text\"}\n");
        QCOMPARE(QString::fromStdString(c.readLine()), QString("ok"));
        c.sendRaw(QByteArray("{\"cmd\":\"locate\",\"image\":\"") + images_[0].toUtf8() + "\"}\n");
        const QString line = QString::fromStdString(c.readLine());
        int picks = 0;
        for (const json& i : truth_[images_[0]]["instances"]) picks += i["pick"].is_object();
        QCOMPARE(line, QString("ok %1 %2").arg(truth_[images_[0]]["instances"].size()).arg(picks));
        c.sendRaw("{\"cmd\":\"next_pick\"}\n");
        QVERIFY(visguide::server::parseTextPick(c.readLine()).has_value());
        c.sendRaw("{\"cmd\":\"status\",\"reply\":\"json\"}\n");  // one request back to JSON
        QVERIFY(json::parse(c.readLine()).value("ok", false));
        c.sendRaw("{\"cmd\":\"nonsense\"}\n");
        QVERIFY(QString::fromStdString(c.readLine()).startsWith("error unknown cmd"));
    }

    void errors_areRepliesAndTheConnectionStaysUsable_data() {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<QString>("error");
        QTest::newRow("unknown cmd") << QByteArray("{\"cmd\":\"dance\"}") << "unknown cmd 'dance'";
        QTest::newRow("bad JSON") << QByteArray("{\"cmd\":\"locate\",") << "not a JSON request";
        QTest::newRow("not UTF-8") << QByteArray("{\"cmd\":\"\xff\xfe\"}") << "not a JSON request";
        QTest::newRow("an array") << QByteArray("[1,2]") << "a JSON object with a \"cmd\"";
        QTest::newRow("no cmd") << QByteArray("{\"image\":\"a.png\"}") << "\"cmd\" string";
        QTest::newRow("cmd a number") << QByteArray("{\"cmd\":7}") << "\"cmd\" string";
        QTest::newRow("nested 100 deep")
            << QByteArray("{\"cmd\":\"status\",\"x\":" + QByteArray(100, '[') +
                          QByteArray(100, ']') + "}")
            << "nests 101 levels deep";
        QTest::newRow("locate without image")
            << QByteArray("{\"cmd\":\"locate\"}") << "locate needs \"image\"";
        QTest::newRow("missing image")
            << QByteArray("{\"cmd\":\"locate\",\"image\":\"/nonexistent/part.png\"}")
            << "/nonexistent/part.png";
        QTest::newRow("reply mode unknown")
            << QByteArray("{\"cmd\":\"status\",\"reply\":\"xml\"}") << "\"reply\" must be";
        QTest::newRow("grab not a bool")
            << QByteArray("{\"cmd\":\"next_pick\",\"grab\":\"yes\"}") << "\"grab\" must be";
        QTest::newRow("oversized line")
            << QByteArray("{\"cmd\":\"locate\",\"image\":\"" + QByteArray(70000, 'a') + "\"}")
            << "request line longer than 65536 bytes";
        QTest::newRow("oversized without newline for long")
            << QByteArray(200000, ' ') + "{\"cmd\":\"status\"}"
            << "request line longer than 65536 bytes";
    }

    void errors_areRepliesAndTheConnectionStaysUsable() {
        QFETCH(QByteArray, line);
        QFETCH(QString, error);
        VisionClient c;
        connectClient(c);
        c.sendRaw(line + "\n");
        const json reply = json::parse(c.readLine());
        QVERIFY2(!reply.value("ok", true), reply.dump().c_str());
        QVERIFY2(QString::fromStdString(reply["error"]).contains(error), reply.dump().c_str());
        QVERIFY(!QString::fromStdString(reply["error"]).contains('\n'));
        const json status = c.call({{"cmd", "status"}, {"id", 42}});
        QVERIFY2(status.value("ok", false), status.dump().c_str());
        QCOMPARE(status["id"].get<int>(), 42);
    }

    void lineLimit_exactly64KiBIsServed() {
        VisionClient c;
        connectClient(c);
        const QByteArray head = "{\"cmd\":\"status\",\"pad\":\"";
        const QByteArray tail = "\"}";
        const QByteArray line = head + QByteArray(65536 - head.size() - tail.size(), 'p') + tail;
        QCOMPARE(line.size(), 65536);
        c.sendRaw(line + "\n");
        QVERIFY(json::parse(c.readLine()).value("ok", false));
        c.sendRaw(line + "p\n");
        QVERIFY(!json::parse(c.readLine()).value("ok", true));
    }

    void token_isCheckedBeforeAnyRequest() {
        QString why;
        const auto s = startServer(baseArgs() + QStringList{"--token", "s3cret"}, &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        json r = c.call({{"cmd", "status"}});
        QVERIFY(!r.value("ok", true));
        QVERIFY2(QString::fromStdString(r["error"]).contains("token is required"),
                 r.dump().c_str());
        r = c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}});
        QVERIFY(!r.value("ok", true));
        QVERIFY(!r.contains("instances"));
        // An image sent before the token is skipped, not held, and refused.
        QFile file(images_[0]);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const std::string image = file.readAll().toStdString();
        r = c.callWithImage({{"cmd", "locate"}}, image);
        QVERIFY2(QString::fromStdString(r.value("error", "")).contains("token is required"),
                 r.dump().c_str());
        r = c.callWithImage({{"cmd", "locate"}, {"token", "s3cret"}}, image);
        QVERIFY2(r.value("ok", false) && !r["instances"].empty(), r.dump().c_str());
        r = c.call({{"cmd", "auth"}, {"token", "wrong"}});
        QCOMPARE(QString::fromStdString(r["error"]), QString("wrong token"));
        r = c.call({{"cmd", "auth"}, {"token", "s3cret"}});
        QVERIFY2(r.value("ok", false), r.dump().c_str());
        QVERIFY(c.call({{"cmd", "status"}}).value("ok", false));

        // A token with each request (a robot that connects for every request).
        VisionClient once;
        once.connectTo(s->address);
        QVERIFY(once.call({{"cmd", "status"}, {"token", "s3cret"}}).value("ok", false));

        // Three wrong tokens and the connection is closed.
        VisionClient guesser;
        guesser.connectTo(s->address);
        for (const char* t : {"a", "b"})
            QVERIFY(!guesser.call({{"cmd", "auth"}, {"token", t}}).value("ok", true));
        guesser.sendRaw("{\"cmd\":\"auth\",\"token\":\"c\"}\n");
        QVERIFY(!json::parse(guesser.readLine()).value("ok", true));
        QVERIFY(guesser.waitForClose(5000));
    }

    void fourClients_atOnce_getTheirOwnReplies() {
        constexpr int kClients = 4, kRounds = 2;
        std::atomic<int> good{0};
        std::vector<std::string> failures(kClients);
        std::vector<std::thread> threads;
        for (int k = 0; k < kClients; ++k)
            threads.emplace_back([&, k] {
                try {
                    VisionClient c;
                    c.connectTo(server_->address);
                    for (int r = 0; r < kRounds; ++r) {
                        const QString image = images_[(k + r) % images_.size()];
                        const json reply = c.call({{"cmd", "locate"},
                                                   {"image", image.toStdString()},
                                                   {"id", k * 100 + r}});
                        if (reply["id"] != k * 100 + r || !reply.value("ok", false) ||
                            locateFields(reply) != locateFields(truth_.at(image)))
                            throw std::runtime_error("wrong reply for " + image.toStdString() +
                                                     ": " + reply.dump().substr(0, 300));
                        ++good;
                    }
                } catch (const std::exception& e) {
                    failures[static_cast<size_t>(k)] = e.what();
                }
            });
        for (std::thread& t : threads) t.join();
        for (const std::string& f : failures) QVERIFY2(f.empty(), f.c_str());
        QCOMPARE(good.load(), kClients * kRounds);
    }

    void pipelinedRequests_areAnsweredInOrder() {
        VisionClient c;
        connectClient(c);
        QByteArray lines;
        for (int i = 0; i < 50; ++i)
            lines += (i == 20 ? QByteArray("{\"cmd\":\"nope\",\"id\":20}")
                              : "{\"cmd\":\"status\",\"id\":" + QByteArray::number(i) + "}") +
                     "\n";
        c.sendRaw(lines);  // in one write, before reading any reply
        for (int i = 0; i < 50; ++i) {
            const json r = json::parse(c.readLine());
            QCOMPARE(r["id"].get<int>(), i);
            QCOMPARE(r.value("ok", false), i != 20);
        }
    }

    void oneClientTooMany_isToldAndClosed() {
        QString why;
        const auto s = startServer(baseArgs(), &why);
        QVERIFY2(s, qPrintable(why));
        std::vector<std::unique_ptr<VisionClient>> clients;
        for (int i = 0; i < visguide::limits::kMaxServerClients; ++i) {
            clients.push_back(std::make_unique<VisionClient>());
            clients.back()->connectTo(s->address);
        }
        // Every one of them is served (so the server has taken each), the next one is not.
        for (auto& c : clients) QVERIFY(c->call({{"cmd", "status"}}).value("ok", false));
        VisionClient extra;
        extra.connectTo(s->address);
        const json r = json::parse(extra.readLine());
        QVERIFY2(QString::fromStdString(r["error"]).contains("too many clients"), r.dump().c_str());
        QVERIFY(extra.waitForClose(5000));
        clients.pop_back();  // one leaves: there is room again
        QTest::qWait(200);
        VisionClient again;
        again.connectTo(s->address);
        QVERIFY(again.call({{"cmd", "status"}}).value("ok", false));
    }

    void clientsThatVanish_holdNothing() {
        {
            VisionClient half;
            connectClient(half);
            half.sendRaw("{\"cmd\":\"locate\",\"ima");  // mid-line
        }
        {
            VisionClient gone;
            connectClient(gone);
            gone.sendRaw(QByteArray("{\"cmd\":\"locate\",\"image\":\"") + images_[1].toUtf8() +
                         "\"}\n");  // mid-request: it leaves before the reply
        }
        VisionClient c;
        connectClient(c);
        QElapsedTimer t;
        t.start();
        int clients = -1;
        while (t.elapsed() < 10000) {
            const json s = c.call({{"cmd", "status"}});
            clients = s["clients"].get<int>();
            if (clients == 1) break;
            QTest::qWait(50);
        }
        QCOMPARE(clients, 1);  // only this one
        QVERIFY(
            c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}}).value("ok", false));
    }

    void idleClient_isClosedAfterTheTimeout() {
        QString why;
        const auto s = startServer(baseArgs() + QStringList{"--idle-timeout", "1"}, &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient silent;
        silent.connectTo(s->address);
        QVERIFY(silent.waitForClose(5000));
        VisionClient partial;  // a line begun and never ended counts as nothing
        partial.connectTo(s->address);
        partial.sendRaw("{\"cmd\":");
        QVERIFY(partial.waitForClose(5000));
        VisionClient busy;
        busy.connectTo(s->address);
        for (int i = 0; i < 3; ++i) {
            QVERIFY(busy.call({{"cmd", "status"}}).value("ok", false));
            QTest::qWait(600);  // under the timeout each time, over it in all
        }
    }

    void reload_readsTheDatabaseAgain() {
        VisionClient c;
        connectClient(c);
        const json r = c.call({{"cmd", "reload"}});
        QVERIFY2(r.value("ok", false), r.dump().c_str());
        QCOMPARE(r["classes"].size(), size_t(4));
        const json s = c.call({{"cmd", "status"}});
        QVERIFY(s["classes"] == r["classes"]);
        QVERIFY(s["last_image"].is_null());  // its picks came from the classes before
    }

    void reload_ofABrokenDatabase_keepsTheClassesInUse() {
        const QString db = dir_.filePath("reload.db");
        QVERIFY(QFile::copy(db_, db));
        QString why;
        const auto s = startServer({"--db", db, "--calib", cal_, "--port", "0"}, &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        QFile f(db);
        QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
        f.write("not a database any more");
        f.close();
        const json r = c.call({{"cmd", "reload"}});
        QVERIFY(!r.value("ok", true));
        const json l = c.call({{"cmd", "locate"}, {"image", images_[0].toStdString()}});
        QVERIFY(locateFields(l) == locateFields(truth_[images_[0]]));
        const json g = c.call({{"cmd", "grab"}});  // started without --source
        QVERIFY2(QString::fromStdString(g["error"]).contains("no image source"), g.dump().c_str());
    }

    void sigterm_answersTheRequestInProgressAndExitsZero() {
        QString why;
        const auto s = startServer(baseArgs(), &why);
        QVERIFY2(s, qPrintable(why));
        VisionClient c;
        c.connectTo(s->address);
        VisionClient idle;
        idle.connectTo(s->address);
        // Two requests in one write: once the first reply is here, the second is with the
        // worker (the server hands it over as it sends the first reply).
        const QByteArray locate =
            QByteArray("{\"cmd\":\"locate\",\"image\":\"") + images_[1].toUtf8() + "\"}\n";
        c.sendRaw(locate + locate);
        QVERIFY(json::parse(c.readLine(20000)).value("ok", false));
        QCOMPARE(::kill(static_cast<pid_t>(s->pid()), SIGTERM), 0);
        const json reply = json::parse(c.readLine(20000));
        QVERIFY2(reply.value("ok", false), reply.dump().c_str());
        QVERIFY(locateFields(reply) == locateFields(truth_[images_[1]]));
        QVERIFY(c.waitForClose(5000));
        QVERIFY(idle.waitForClose(5000));
        QVERIFY(s->process->waitForFinished(10000));
        QCOMPARE(s->process->exitStatus(), QProcess::NormalExit);
        QCOMPARE(s->process->exitCode(), 0);
        VisionClient late;
        QVERIFY_EXCEPTION_THROWN(late.connectTo(s->address, 1000), VisionClientError);
    }

    void badStartupArguments_exit2WithOneLine_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("error");
        QTest::newRow("port out of range") << QStringList{"--port", "70000"} << "--port";
        QTest::newRow("port not a number") << QStringList{"--port", "http"} << "--port";
        QTest::newRow("bind not an address") << QStringList{"--bind", "example"} << "--bind";
        QTest::newRow("source of no kind") << QStringList{"--source", "tape:1"} << "--source";
        QTest::newRow("source folder missing")
            << QStringList{"--source", "folder:/nonexistent"} << "/nonexistent";
        QTest::newRow("empty token") << QStringList{"--token", ""} << "--token";
        QTest::newRow("token with a space") << QStringList{"--token", "a b"} << "--token";
        QTest::newRow("idle timeout negative")
            << QStringList{"--idle-timeout", "-1"} << "--idle-timeout";
        QTest::newRow("unknown option") << QStringList{"--verbose", "1"} << "unknown option";
        QTest::newRow("missing database")
            << QStringList{"--db", "/nonexistent/m.db"} << "/nonexistent/m.db";
    }

    void badStartupArguments_exit2WithOneLine() {
        QFETCH(QStringList, args);
        QFETCH(QString, error);
        QStringList a{"serve", "--db", db_, "--calib", cal_, "--port", "0"};
        for (int i = 0; i + 1 < args.size(); i += 2) {
            const int at = a.indexOf(args[i]);
            if (at >= 0)
                a[at + 1] = args[i + 1];
            else
                a << args[i] << args[i + 1];
        }
        const CliRun r = runProgram(QStringLiteral(VISGUIDE_CLI), a, 20000);
        QVERIFY2(r.code == 2, qPrintable(describe(r, a)));
        QCOMPARE(r.errLines(), 1);
        QVERIFY2(r.errLine().contains(error), qPrintable(r.errLine()));
        QVERIFY(r.out.isEmpty());  // never "listening on"
    }

    void portInUse_exit2() {
        const QString port = QString::fromStdString(server_->address).section(':', -1);
        const QStringList a{"serve", "--db", db_, "--calib", cal_, "--port", port};
        const CliRun r = runProgram(QStringLiteral(VISGUIDE_CLI), a, 20000);
        QVERIFY2(r.code == 2, qPrintable(describe(r, a)));
        QVERIFY2(r.errLine().contains("cannot listen on 127.0.0.1:" + port),
                 qPrintable(r.errLine()));
    }
};

QTEST_GUILESS_MAIN(ServeCommandTest)
#include "ServeCommandTest.moc"
