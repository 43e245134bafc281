#pragma once
// ConveyorCounterModel: the Conveyor page's counters as a two-column table (counter, value).
// While a run plays, the live counts of the cell's running tally (images, grasps, picked,
// collisions, grasp failed); when it ends, the full RunReport (skipped, missed, picks/min,
// cycle time, sim speed-up, ...). A report figure not known yet shows as a dash.
// Qt::UserRole gives the raw number (an invalid QVariant while unknown).
#include <QAbstractTableModel>
#include <optional>

#include "cell/CellEvent.h"
#include "cell/RunReport.h"

namespace visguide::ui {

class ConveyorCounterModel : public QAbstractTableModel {
    Q_OBJECT
  public:
    enum Counter {
        Images,
        Grasps,
        Picked,
        Collisions,
        GraspFailed,  // live
        Parts,
        PartsSeen,
        Skipped,
        Missed,
        NotSeen,
        FalseTracks,  // from the report
        GraspErrorMean,
        GraspErrorMax,
        CycleTime,
        PicksPerMin,
        RobotLimit,
        SimSpeedup,
        CounterCount
    };
    enum Column { Name, Value, ColumnCount };

    explicit ConveyorCounterModel(QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation o, int role = Qt::DisplayRole) const override;

    // The number shown for a counter, nullopt while unknown.
    std::optional<double> value(Counter c) const;
    QString text(Counter c) const;
    const CellTally& tally() const { return tally_; }
    bool hasReport() const { return report_.has_value(); }

  public slots:
    void clear();
    void setTally(const visguide::CellTally& tally);
    // The end of a run: every counter from the report (the live ones too: the report also counts
    // the empty-belt images that sent no event).
    void setReport(const visguide::RunReport& report);

  private:
    CellTally tally_;
    std::optional<RunReport> report_;
};

}  // namespace visguide::ui
