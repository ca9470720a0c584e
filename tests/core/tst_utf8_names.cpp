// Names from files that are not valid UTF-8 (bad-inputs: a .skeleton or glTF joint name
// with stray bytes): well-formedness by RFC 3629 cases written out by hand, replacement of
// maximal subparts with U+FFFD, and the builders (skeleton, clip, character) replacing and
// warning with the byte offset, so whatever Skinspect writes afterwards is valid UTF-8.

#include <QtTest>

#include "core/animation.h"
#include "core/internal/utf8.h"
#include "core/skeleton.h"

using namespace core;
using internal::firstInvalidUtf8;
using internal::replaceInvalidUtf8;

namespace {
constexpr auto npos = std::string_view::npos;
const std::string kFffd = "\xEF\xBF\xBD";
}  // namespace

class TestUtf8Names : public QObject {
    Q_OBJECT
private slots:
    void wellFormed() {
        QCOMPARE(firstInvalidUtf8("hips"), npos);
        QCOMPARE(firstInvalidUtf8("h\xC3\xA9ros"), npos);      // é
        QCOMPARE(firstInvalidUtf8("\xE2\x82\xAC"), npos);      // €
        QCOMPARE(firstInvalidUtf8("\xF0\x9F\x98\x80"), npos);  // U+1F600
        QCOMPARE(firstInvalidUtf8("\xF4\x8F\xBF\xBF"), npos);  // U+10FFFF
    }
    void illFormed() {
        QCOMPARE(firstInvalidUtf8("ab\x80"), size_t(2));            // lone continuation
        QCOMPARE(firstInvalidUtf8("\xC0\xAF"), size_t(0));          // overlong '/'
        QCOMPARE(firstInvalidUtf8("x\xE0\x80\xAF"), size_t(1));     // overlong, 3 bytes
        QCOMPARE(firstInvalidUtf8("\xED\xA0\x80"), size_t(0));      // surrogate D800
        QCOMPARE(firstInvalidUtf8("\xF4\x90\x80\x80"), size_t(0));  // above U+10FFFF
        QCOMPARE(firstInvalidUtf8("abc\xE2\x82"), size_t(3));       // truncated at the end
        QCOMPARE(firstInvalidUtf8("\xFF"), size_t(0));
    }
    void replacesMaximalSubparts() {
        // "\xE2\x82" is one maximal subpart (a valid prefix of a 3-byte sequence): one U+FFFD.
        QCOMPARE(replaceInvalidUtf8("a\xE2\x82z"), "a" + kFffd + "z");
        // \xC0 and \xAF are each their own subpart: two replacements.
        QCOMPARE(replaceInvalidUtf8("\xC0\xAF"), kFffd + kFffd);
        QCOMPARE(replaceInvalidUtf8("ok"), std::string("ok"));
        QCOMPARE(firstInvalidUtf8(replaceInvalidUtf8("\xFF\xFE\xE0\x80")), npos);
    }
    void skeletonNamesAreReplacedWithAWarning() {
        RawSkeleton raw{{"root",
                         "arm\xFF"
                         "1"},
                        {-1, 0}};
        Report report;
        std::optional<Skeleton> s = buildSkeleton(raw, report, "bad.skeleton");
        QVERIFY(s);
        QCOMPARE(s->name(1), "arm" + kFffd + "1");
        QVERIFY(report.hasWarnings());
        QVERIFY2(QString::fromStdString(report.text()).contains("joint 1") &&
                     QString::fromStdString(report.text()).contains("offset 3"),
                 report.text().c_str());
    }
    void replacementStillMeetsUniqueness() {
        RawSkeleton raw{{"a\xFF", "a\xFE"}, {-1, 0}};  // both become "a\uFFFD"
        Report report;
        QVERIFY(!buildSkeleton(raw, report));
        QVERIFY(QString::fromStdString(report.firstError()).contains("duplicate"));
    }
    void clipNamesAreReplaced() {
        RawAnimation raw{"walk\xC3", 25.0f, {Pose(1)}};
        Report report;
        std::optional<Animation> a = buildAnimation(std::move(raw), report);
        QVERIFY(a);
        QCOMPARE(a->name(), "walk" + kFffd);
        QVERIFY(report.hasWarnings());
    }
};

QTEST_APPLESS_MAIN(TestUtf8Names)
#include "tst_utf8_names.moc"
