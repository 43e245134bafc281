#include "models/ConveyorCounterModel.h"

namespace visguide::ui {

namespace {
struct CounterInfo {
    const char* name;
    int decimals;  // 0: a count
};
// In Counter order.
const CounterInfo kInfo[ConveyorCounterModel::CounterCount] = {
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Images"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Grasps"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Picked"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Collisions"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Grasp failed"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Parts on the belt"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Parts seen"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Skipped (no clear grip)"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Missed (robot busy)"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Not seen"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "False tracks"), 0},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Grasp error mean [mm]"), 2},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Grasp error max [mm]"), 2},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Cycle time [s]"), 2},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Picks per minute"), 1},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Robot limit [picks/min]"), 1},
    {QT_TRANSLATE_NOOP("ConveyorCounterModel", "Sim speed-up"), 1},
};
}  // namespace

ConveyorCounterModel::ConveyorCounterModel(QObject* parent) : QAbstractTableModel(parent) {}

int ConveyorCounterModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : CounterCount;
}
int ConveyorCounterModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

std::optional<double> ConveyorCounterModel::value(Counter c) const {
    if (report_) {
        const RunReport& r = *report_;
        switch (c) {
            case Images:
                return r.images;
            case Grasps:
                return tally_.grasps;  // the report keeps no grasp count of its own
            case Picked:
                return r.picked;
            case Collisions:
                return r.collisions;
            case GraspFailed:
                return r.grasp_failed;
            case Parts:
                return r.parts;
            case PartsSeen:
                return r.parts_seen;
            case Skipped:
                return r.skipped_no_clear_grip;
            case Missed:
                return r.missed;
            case NotSeen:
                return r.not_seen;
            case FalseTracks:
                return r.false_tracks;
            case GraspErrorMean:
                return r.grasp_error_mean_mm;
            case GraspErrorMax:
                return r.grasp_error_max_mm;
            case CycleTime:
                return r.cycle_time_s;
            case PicksPerMin:
                return r.picks_per_min;
            case RobotLimit:
                return r.robot_limit_picks_per_min;
            case SimSpeedup:
                return r.sim_speedup;
            case CounterCount:
                break;
        }
        return std::nullopt;
    }
    switch (c) {
        case Images:
            return tally_.images;
        case Grasps:
            return tally_.grasps;
        case Picked:
            return tally_.picked;
        case Collisions:
            return tally_.collisions;
        case GraspFailed:
            return tally_.grasp_failed;
        default:
            return std::nullopt;
    }
}

QString ConveyorCounterModel::text(Counter c) const {
    const std::optional<double> v = value(c);
    if (!v) return QStringLiteral("\u2013");
    return QString::number(*v, 'f', kInfo[c].decimals);
}

QVariant ConveyorCounterModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || index.row() >= CounterCount || index.column() >= ColumnCount) return {};
    const auto c = Counter(index.row());
    if (role == Qt::DisplayRole) return index.column() == Name ? tr(kInfo[c].name) : text(c);
    if (role == Qt::UserRole && index.column() == Value) {
        const std::optional<double> v = value(c);
        return v ? QVariant(*v) : QVariant();
    }
    if (role == Qt::TextAlignmentRole && index.column() == Value)
        return int(Qt::AlignRight | Qt::AlignVCenter);
    return {};
}

QVariant ConveyorCounterModel::headerData(int section, Qt::Orientation o, int role) const {
    if (role != Qt::DisplayRole || o != Qt::Horizontal) return {};
    return section == Name ? tr("Counter") : section == Value ? tr("Value") : QVariant();
}

void ConveyorCounterModel::clear() {
    tally_ = {};
    report_.reset();
    emit dataChanged(index(0, Value), index(CounterCount - 1, Value));
}

void ConveyorCounterModel::setTally(const CellTally& tally) {
    tally_ = tally;
    emit dataChanged(index(Images, Value), index(GraspFailed, Value));
}

void ConveyorCounterModel::setReport(const RunReport& report) {
    report_ = report;
    emit dataChanged(index(0, Value), index(CounterCount - 1, Value));
}

}  // namespace visguide::ui
