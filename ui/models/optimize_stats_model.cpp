#include "ui/models/optimize_stats_model.h"

#include "core/common/printable_text.h"

namespace rigscope::ui {

namespace {

// internalId: 0 for a clip row, clip + 1 for a track row of that clip.
constexpr quintptr kClipRow = 0;

// Blank where the file stores what the rule kept, so that the cells that differ stand out.
QVariant fileKeys(std::uint64_t keysAfter, std::uint64_t fileKeysAfter)
{
    return fileKeysAfter == keysAfter ? QVariant(QString()) : QVariant(qulonglong(fileKeysAfter));
}

QVariant totalsData(const ClipStats& clip, int column, bool rotationAsDistance)
{
    const ReductionTotals& totals = clip.totals;
    switch (column) {
    case OptimizeStatsModel::KeysBeforeColumn: return qulonglong(totals.keysBefore);
    case OptimizeStatsModel::KeysAfterColumn: return qulonglong(totals.keysAfter);
    case OptimizeStatsModel::FileKeysAfterColumn: return fileKeys(totals.keysAfter, totals.fileKeysAfter);
    case OptimizeStatsModel::SameTimeColumn: return qulonglong(totals.removedSameTime);
    case OptimizeStatsModel::ConstantColumn: return qulonglong(totals.removedConstant);
    case OptimizeStatsModel::ToleranceColumn: return qulonglong(totals.removedByTolerance);
    case OptimizeStatsModel::BytesBeforeColumn: return qulonglong(totals.bytesBefore);
    case OptimizeStatsModel::BytesAfterColumn: return qulonglong(totals.bytesAfter);
    case OptimizeStatsModel::SavedColumn: return QString::number(totals.percentBytesSaved(), 'f', 1);
    case OptimizeStatsModel::MaxErrorColumn:
        return QString::fromStdString(describeMaxErrors(clip.tracks, rotationAsDistance));
    default: return {};
    }
}

QVariant trackData(const TrackStats& track, int column, bool rotationAsDistance)
{
    switch (column) {
    case OptimizeStatsModel::NameColumn:
        return track.nodeName.empty() ? QStringLiteral("node %1").arg(track.node)
                                      : printableText(QString::fromStdString(track.nodeName));
    case OptimizeStatsModel::PathColumn: return QLatin1String(toString(track.path));
    case OptimizeStatsModel::InterpolationColumn: return QLatin1String(toString(track.interpolation));
    case OptimizeStatsModel::KeysBeforeColumn: return qulonglong(track.keysBefore);
    case OptimizeStatsModel::KeysAfterColumn: return qulonglong(track.keysAfter);
    case OptimizeStatsModel::FileKeysAfterColumn: return fileKeys(track.keysAfter, track.fileKeysAfter);
    case OptimizeStatsModel::SameTimeColumn: return qulonglong(track.removedSameTime);
    case OptimizeStatsModel::ConstantColumn: return qulonglong(track.removedConstant);
    case OptimizeStatsModel::ToleranceColumn: return qulonglong(track.removedByTolerance);
    case OptimizeStatsModel::BytesBeforeColumn: return qulonglong(track.bytesBefore);
    case OptimizeStatsModel::BytesAfterColumn: return qulonglong(track.bytesAfter);
    case OptimizeStatsModel::SavedColumn:
        return track.bytesBefore == 0
                   ? QString::number(0.0, 'f', 1)
                   : QString::number(100.0 * double(track.bytesBefore - track.bytesAfter) / double(track.bytesBefore),
                                     'f', 1);
    case OptimizeStatsModel::MaxErrorColumn:
        return QString::fromStdString(formatMaxError(track.path, track.maxError, rotationAsDistance));
    default: return {};
    }
}

} // namespace

void OptimizeStatsModel::setStats(FileStats stats)
{
    beginResetModel();
    m_stats = std::move(stats);
    endResetModel();
}

QModelIndex OptimizeStatsModel::index(int row, int column, const QModelIndex& parent) const
{
    if (row < 0 || column < 0 || column >= ColumnCount)
        return {};
    if (!parent.isValid())
        return row < static_cast<int>(m_stats.clips.size()) ? createIndex(row, column, kClipRow) : QModelIndex();
    if (parent.internalId() != kClipRow || parent.column() != 0)
        return {};
    const auto& tracks = m_stats.clips[std::size_t(parent.row())].tracks;
    return row < static_cast<int>(tracks.size()) ? createIndex(row, column, quintptr(parent.row() + 1)) : QModelIndex();
}

QModelIndex OptimizeStatsModel::parent(const QModelIndex& child) const
{
    if (!child.isValid() || child.internalId() == kClipRow)
        return {};
    return createIndex(int(child.internalId() - 1), 0, kClipRow);
}

int OptimizeStatsModel::rowCount(const QModelIndex& parent) const
{
    if (!parent.isValid())
        return static_cast<int>(m_stats.clips.size());
    if (parent.internalId() != kClipRow || parent.column() != 0)
        return 0;
    return static_cast<int>(m_stats.clips[std::size_t(parent.row())].tracks.size());
}

int OptimizeStatsModel::columnCount(const QModelIndex&) const
{
    return ColumnCount;
}

QVariant OptimizeStatsModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    if (role == Qt::TextAlignmentRole && index.column() >= KeysBeforeColumn)
        return QVariant::fromValue(Qt::Alignment(Qt::AlignRight | Qt::AlignVCenter));
    if (role != Qt::DisplayRole)
        return {};
    if (index.internalId() == kClipRow) {
        const ClipStats& clip = m_stats.clips[std::size_t(index.row())];
        if (index.column() == NameColumn)
            return clip.name.empty() ? tr("(clip %1)").arg(index.row())
                                     : printableText(QString::fromStdString(clip.name));
        if (index.column() == PathColumn)
            return tr("%n track(s)", nullptr, int(clip.totals.tracks));
        return totalsData(clip, index.column(), m_rotationAsDistance);
    }
    const ClipStats& clip = m_stats.clips[std::size_t(index.internalId() - 1)];
    return trackData(clip.tracks[std::size_t(index.row())], index.column(), m_rotationAsDistance);
}

QVariant OptimizeStatsModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    static const char* const names[ColumnCount] = {
        QT_TR_NOOP("Clip / node"),  QT_TR_NOOP("Path"),         QT_TR_NOOP("Interpolation"), QT_TR_NOOP("Keys before"),
        QT_TR_NOOP("Keys after"),   QT_TR_NOOP("Keys in file"), QT_TR_NOOP("Same time"),     QT_TR_NOOP("Constant"),
        QT_TR_NOOP("By tolerance"), QT_TR_NOOP("Bytes before"), QT_TR_NOOP("Bytes after"),   QT_TR_NOOP("Saved %"),
        QT_TR_NOOP("Max error"),
    };
    return section >= 0 && section < ColumnCount ? tr(names[section]) : QVariant();
}

} // namespace rigscope::ui
