// TargetTable and its model: rows follow the targets by number (updated in place, removed,
// appended), the texts the officer reads, sorting by value with unknowns last, and the
// selection shared with the other views through TargetSelection.

#include "gui/target_table.h"

#include "gui/target_selection.h"
#include "gui/target_table_model.h"

#include <cmath>
#include <limits>

#include "gui_test_support.h"
#include <QHeaderView>
#include <QSignalSpy>

namespace lookout::gui {
namespace {

Target MakeTarget(int id, double range_m, double tcpa_s = 300.0) {
  Target t;
  t.id = id;
  t.state = TrackState::kTracking;
  t.range_m = range_m;
  t.bearing_deg = 5.4;
  t.course_deg = 359.7;
  t.speed_kn = 12.34;
  t.cpa_m = 926.0;
  t.tcpa_s = tcpa_s;
  t.confidence = 0.876;
  t.vector_valid = true;
  t.course_sd_deg = 2.4;
  t.speed_sd_kn = 0.31;
  return t;
}

QString Cell(const QAbstractItemModel* model, int row, int column) {
  return model->index(row, column).data().toString();
}

}  // namespace

class TargetTableTest : public QObject {
  Q_OBJECT

 private slots:
  void ModelFollowsTargetsByNumber();
  void CellsReadAsTheOfficerExpects();
  void SortsByValueWithUnknownsLast();
  void SelectionIsSharedBothWays();
};

void TargetTableTest::ModelFollowsTargetsByNumber() {
  TargetTableModel model;
  QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
  QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
  model.SetTargets({MakeTarget(3, 1000.0), MakeTarget(7, 2000.0)});
  QCOMPARE(model.rowCount(), 2);
  QCOMPARE(inserted.count(), 2);
  // 3 updated in place, 7 gone, 9 new.
  model.SetTargets({MakeTarget(3, 1100.0), MakeTarget(9, 500.0)});
  QCOMPARE(model.rowCount(), 2);
  QCOMPARE(removed.count(), 1);
  QCOMPARE(inserted.count(), 3);
  QCOMPARE(model.RowOf(3), 0);
  QCOMPARE(model.RowOf(9), 1);
  QCOMPARE(model.RowOf(7), -1);
  QCOMPARE(Cell(&model, 0, TargetTableModel::kRangeM), QStringLiteral("1100 m"));
  model.SetTargets({});
  QCOMPARE(model.rowCount(), 0);
}

void TargetTableTest::CellsReadAsTheOfficerExpects() {
  TargetTableModel model;
  Target manual = MakeTarget(12, 1852.0 * 1.234);
  manual.origin = TargetOrigin::kManual;
  Target acquiring = MakeTarget(13, 700.0, -40.0);
  acquiring.state = TrackState::kAcquiring;
  acquiring.course_deg = acquiring.speed_kn = acquiring.cpa_m = std::nan("");
  model.SetTargets({manual, acquiring});
  QCOMPARE(Cell(&model, 0, TargetTableModel::kNumber), QStringLiteral("12"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kState), QStringLiteral("tracking (manual)"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kRangeNm), QStringLiteral("1.23 NM"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kRangeM), QStringLiteral("2285 m"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kBearing), QStringLiteral("005°"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kCourse), QStringLiteral("000° ±2°"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kSpeed), QStringLiteral("12.3 kn ±0.3"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kCpa), QStringLiteral("0.50 NM"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kTcpa), QStringLiteral("5:00"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kConfidence), QStringLiteral("88 %"));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kState), QStringLiteral("acquiring"));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kCourse), QStringLiteral("—"));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kSpeed), QStringLiteral("—"));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kTcpa), QStringLiteral("-0:40"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kSource), QStringLiteral("camera"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kName), QStringLiteral("—"));

  // Tracking before its vector is valid: provisional, in parentheses, without the ±.
  Target provisional = MakeTarget(14, 900.0);
  provisional.vector_valid = false;
  model.SetTargets({provisional});
  QCOMPARE(Cell(&model, 0, TargetTableModel::kState), QStringLiteral("tracking, vector acquiring"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kCourse), QStringLiteral("(000°)"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kCpa), QStringLiteral("(0.50 NM)"));

  // A fused target and an AIS-only station (issue 18); a camera target without a partner is
  // marked once AIS is about.
  TargetRow fused{MakeTarget(15, 1200.0), TargetSource::kFused, 211876540, "BALTIC STAR", true, {}};
  TargetRow alone{MakeTarget(16, 600.0), TargetSource::kCamera, 0, {}, true, {}};
  TargetRow ais{
      MakeTarget(AisRowId(219004567), 2600.0), TargetSource::kAis, 219004567, {}, true, {}};
  fused.heading_deg = 40.0;  // own heading known: bearing and course true, as radar shows them
  TargetRow pairing{MakeTarget(17, 800.0), TargetSource::kCamera, 0, {}, true, {}};
  pairing.candidate_mmsi = 211876541;  // in the gate of a station, not yet associated
  model.SetRows({fused, alone, ais, pairing});
  QCOMPARE(Cell(&model, 0, TargetTableModel::kBearing), QStringLiteral("045°T"));
  QVERIFY(Cell(&model, 0, TargetTableModel::kCourse).startsWith(QStringLiteral("040°T")));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kBearing), QStringLiteral("005°"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kSource), QStringLiteral("camera + AIS"));
  QCOMPARE(Cell(&model, 0, TargetTableModel::kName), QStringLiteral("BALTIC STAR (211876540)"));
  QCOMPARE(Cell(&model, 1, TargetTableModel::kSource), QStringLiteral("camera, no AIS"));
  QCOMPARE(Cell(&model, 2, TargetTableModel::kSource), QStringLiteral("AIS"));
  QCOMPARE(Cell(&model, 2, TargetTableModel::kNumber), QStringLiteral("AIS"));
  QCOMPARE(Cell(&model, 2, TargetTableModel::kName), QStringLiteral("219004567"));
  QCOMPARE(Cell(&model, 3, TargetTableModel::kSource), QStringLiteral("camera, AIS pairing"));
  QCOMPARE(model.targets().size(), size_t{3});  // the camera targets only
}

void TargetTableTest::SortsByValueWithUnknownsLast() {
  TargetSelection selection;
  TargetTable table(&selection);
  Target unknown = MakeTarget(4, std::nan(""));
  table.SetTargets({MakeTarget(1, 3000.0), MakeTarget(2, 400.0), unknown, MakeTarget(3, 1200.0)});
  table.sortByColumn(TargetTableModel::kRangeNm, Qt::AscendingOrder);
  const QAbstractItemModel* shown = table.model();
  QCOMPARE(Cell(shown, 0, TargetTableModel::kNumber), QStringLiteral("2"));
  QCOMPARE(Cell(shown, 1, TargetTableModel::kNumber), QStringLiteral("3"));
  QCOMPARE(Cell(shown, 2, TargetTableModel::kNumber), QStringLiteral("1"));
  QCOMPARE(Cell(shown, 3, TargetTableModel::kNumber), QStringLiteral("4"));
  // Values change: the order follows (dynamic sort), the rows stay the same targets.
  table.SetTargets({MakeTarget(1, 100.0), MakeTarget(2, 400.0), unknown, MakeTarget(3, 1200.0)});
  QCOMPARE(Cell(shown, 0, TargetTableModel::kNumber), QStringLiteral("1"));
}

void TargetTableTest::SelectionIsSharedBothWays() {
  TargetSelection selection;
  TargetTable table(&selection);
  table.resize(700, 300);
  table.show();
  QVERIFY(QTest::qWaitForWindowExposed(&table));
  table.SetTargets({MakeTarget(5, 3000.0), MakeTarget(6, 400.0), MakeTarget(8, 1200.0)});
  table.sortByColumn(TargetTableModel::kNumber, Qt::AscendingOrder);
  // Another view selects 8: the table shows it.
  selection.Select(8);
  QModelIndexList rows = table.selectionModel()->selectedRows();
  QCOMPARE(rows.size(), 1);
  QCOMPARE(rows.front().data(TargetTableModel::kIdRole).toInt(), 8);
  // A click on the row of 6 selects 6 everywhere.
  const QRect row_rect = table.visualRect(table.model()->index(1, TargetTableModel::kRangeNm));
  QTest::mouseClick(table.viewport(), Qt::LeftButton, {}, row_rect.center());
  QCOMPARE(selection.selected_id(), 6);
  // The selected target leaves and returns: the selection waits for it.
  table.SetTargets({MakeTarget(5, 3000.0)});
  QCOMPARE(selection.selected_id(), 6);
  table.SetTargets({MakeTarget(5, 3000.0), MakeTarget(6, 390.0)});
  rows = table.selectionModel()->selectedRows();
  QCOMPARE(rows.size(), 1);
  QCOMPARE(rows.front().data(TargetTableModel::kIdRole).toInt(), 6);
  table.grab().save(QDir(testing::OutputDir()).filePath(QStringLiteral("target_table.png")));
}

}  // namespace lookout::gui

int main(int argc, char** argv) {
  return lookout::gui::testing::RunGuiTest<lookout::gui::TargetTableTest>(argc, argv);
}
#include "target_table_test.moc"
