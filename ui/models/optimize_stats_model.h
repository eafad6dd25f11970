#pragma once
// Keyframe reduction statistics (core/optimize FileStats) as a tree: one row per clip with its totals,
// its tracks below it. Columns: Clip / node | Path | Interpolation | Keys before | Keys after | Keys in file |
// Same time | Constant | By tolerance | Bytes before | Bytes after | Saved % | Max error. "Keys after" is the
// reduction rule's result, "Keys in file" what the written file stores (optimize_stats.h); the second is
// shown only where it differs, and bytes are those of the file. The model shows the stats it was given with
// setStats(); it owns that copy (statistics are small plain structs).

#include "core/optimize/optimize_stats.h"

#include <QAbstractItemModel>

namespace rigscope::ui {

class OptimizeStatsModel final : public QAbstractItemModel {
    Q_OBJECT
public:
    enum Column {
        NameColumn,
        PathColumn,
        InterpolationColumn,
        KeysBeforeColumn,
        KeysAfterColumn,
        FileKeysAfterColumn,
        SameTimeColumn,
        ConstantColumn,
        ToleranceColumn,
        BytesBeforeColumn,
        BytesAfterColumn,
        SavedColumn,
        MaxErrorColumn,
        ColumnCount
    };

    using QAbstractItemModel::QAbstractItemModel;

    void setStats(FileStats stats);
    // Whether rotation errors are displacements (an error distance was set) rather than angles: says the unit.
    void setRotationErrorAsDistance(bool distance) { m_rotationAsDistance = distance; }
    const FileStats& stats() const { return m_stats; }

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    bool m_rotationAsDistance = false;
    FileStats m_stats;
};

} // namespace rigscope::ui
