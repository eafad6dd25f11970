#include "ui/panels/optimize_panel.h"

#include "core/common/printable_text.h"
#include "core/optimize/keyframe_optimizer.h"
#include "core/optimize/keys_per_bone.h"
#include "core/optimize/optimized_export.h"
#include "ui/animation/animation_controller.h"
#include "ui/document/character_document.h"
#include "ui/document/user_interaction.h"
#include "ui/models/optimize_stats_model.h"
#include "ui/widgets/reduction_chart.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QDir>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSplitter>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QFutureWatcher>
#include <QTimer>
#include <QTreeView>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentRun>

#include <numbers>

namespace rigscope::ui {

OptimizePanel::OptimizePanel(CharacterDocument& document, UserInteraction& interaction, QWidget* parent)
    : QWidget(parent), m_document(document), m_interaction(interaction)
{
    m_model = new OptimizeStatsModel(this);
    m_mode = new QComboBox(this);
    m_mode->addItem(tr("lossless"), int(OptimizeMode::Lossless));
    m_mode->addItem(tr("meep (seed-compatible)"), int(OptimizeMode::Meep));
    m_mode->addItem(tr("lossy (tolerance)"), int(OptimizeMode::Lossy));
    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setDecimals(6);
    m_tolerance->setRange(0.0, 10.0);
    m_tolerance->setSingleStep(0.0001);
    m_tolerance->setValue(0.0001);
    m_tolerance->setToolTip(tr("Translation / scale / weights tolerance, in the file's units (metres)"));
    m_rotation = new QDoubleSpinBox(this);
    m_rotation->setDecimals(4);
    m_rotation->setRange(0.0, 180.0);
    m_rotation->setSingleStep(0.01);
    m_rotation->setValue(0.01);
    m_rotation->setSuffix(tr(" °"));
    m_errorDistance = new QDoubleSpinBox(this);
    m_errorDistance->setDecimals(3);
    m_errorDistance->setRange(0.0, 1000.0);
    m_errorDistance->setSingleStep(0.1);
    m_errorDistance->setToolTip(tr("When > 0, a rotation's error is the displacement it causes at this distance "
                                   "from the joint (file units)"));
    auto* write = new QPushButton(tr("Write optimized file…"), this);
    m_summary = new QLabel(this);
    m_summary->setWordWrap(true);
    m_playReduced = new QCheckBox(tr("A/B: play the reduced clip"), this);
    m_playReduced->setToolTip(tr("Pose the character with the reduced keys instead of the file's own, to see "
                                 "what the reduction changes"));
    m_playReduced->setEnabled(false);
    m_jointError = new QLabel(this);
    m_jointError->setWordWrap(true);
    m_tree = new QTreeView(this);
    m_tree->setModel(m_model);
    m_tree->setUniformRowHeights(true);
    m_tree->header()->setSectionResizeMode(QHeaderView::ResizeToContents);

    auto* form = new QFormLayout;
    form->addRow(tr("Mode:"), m_mode);
    form->addRow(tr("Tolerance:"), m_tolerance);
    form->addRow(tr("Rotation tolerance:"), m_rotation);
    form->addRow(tr("Error distance:"), m_errorDistance);
    form->addRow(write);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    auto* left = new QVBoxLayout;
    left->addLayout(form);
    left->addWidget(m_summary);
    left->addWidget(m_playReduced);
    left->addWidget(m_jointError);
    left->addStretch(1);
    layout->addLayout(left);
    m_chart = new ReductionChart(this);
    auto* split = new QSplitter(Qt::Horizontal, this);
    split->addWidget(m_tree);
    split->addWidget(m_chart);
    split->setStretchFactor(0, 1);
    split->setStretchFactor(1, 1);
    layout->addWidget(split, 1);

    // Live: every change of a setting schedules an analysis, and a burst of changes (typing, spinning) runs one.
    m_debounce = new QTimer(this);
    m_debounce->setSingleShot(true);
    m_debounce->setInterval(150);
    connect(m_debounce, &QTimer::timeout, this, &OptimizePanel::startAnalysis);
    connect(m_mode, &QComboBox::currentIndexChanged, this, &OptimizePanel::analyse);
    for (QDoubleSpinBox* box : {m_tolerance, m_rotation, m_errorDistance})
        connect(box, &QDoubleSpinBox::valueChanged, this, &OptimizePanel::analyse);
    connect(write, &QPushButton::clicked, this, &OptimizePanel::writeOptimizedFile);
    connect(&m_document, &CharacterDocument::characterChanged, this, &OptimizePanel::analyse);
    updateControls();
}

void OptimizePanel::updateControls()
{
    const bool lossy = static_cast<OptimizeMode>(m_mode->currentData().toInt()) == OptimizeMode::Lossy;
    m_tolerance->setEnabled(lossy);
    m_rotation->setEnabled(lossy);
    m_errorDistance->setEnabled(lossy);
}

void OptimizePanel::analyse()
{
    updateControls();
    ++m_generation;
    m_optimized.reset();
    publishReduction();
    m_debounce->start();
}

void OptimizePanel::setAnimation(AnimationController* animation)
{
    m_animation = animation;
    m_playReduced->setEnabled(animation != nullptr);
    if (!animation)
        return;
    connect(m_playReduced, &QCheckBox::toggled, animation, &AnimationController::setPlayReduced);
    connect(animation, &AnimationController::poseChanged, this, &OptimizePanel::showJointError);
    animation->setPlayReduced(m_playReduced->isChecked());
    publishReduction();
}

void OptimizePanel::publishReduction()
{
    if (m_animation)
        m_animation->setReducedClips(m_optimized ? m_document.opened() : nullptr, m_optimized);
    showJointError();
}

void OptimizePanel::showJointError()
{
    const EvaluatedFrame* frame = m_animation ? m_animation->frame() : nullptr;
    if (!m_animation)
        m_jointError->clear();
    else if (!m_optimized)
        m_jointError->setText(tr("A/B: waiting for the analysis"));
    else if (!frame || frame->maxJointError < 0.0)
        m_jointError->setText(tr("A/B: pick a clip to compare"));
    else
        m_jointError->setText(tr("Playing the %1 clip; max joint error at %2 s: %3 m (%4 mm), world space")
                                  .arg(frame->reduced ? tr("reduced") : tr("original"))
                                  .arg(double(frame->time), 0, 'f', 2)
                                  .arg(frame->maxJointError, 0, 'g', 3)
                                  .arg(frame->maxJointError * 1000.0, 0, 'f', 2));
}

QString OptimizePanel::jointErrorText() const
{
    return m_jointError->text();
}

namespace {

struct Analysis {
    FileStats stats;
    std::vector<BoneKeyCounts> largest; // the chart's bones
    Character optimized;
    OptimizeMode mode;
    std::uint64_t fileBytesBefore = 0, fileBytesAfter = 0; // bytes of the input and of the file to be written
    QString measureError;
};

// What the optimizer reads and changes: the clips, and node names for the statistics. The meshes, which
// are most of a character's memory, are not copied.
Character animationOf(const Character& character)
{
    Character copy;
    copy.sourcePath = character.sourcePath;
    copy.nodes = character.nodes;
    copy.clips = character.clips;
    return copy;
}

} // namespace

void OptimizePanel::startAnalysis()
{
    if (m_running) {
        m_rerun = true; // one analysis at a time: the newest settings run when this one ends
        return;
    }
    const OpenedCharacterPtr opened = m_document.opened();
    if (!opened || opened->character.clips.empty()) {
        m_model->setStats({});
        m_chart->setBones({});
        m_summary->setText(opened ? tr("This character has no clips.") : QString());
        return;
    }
    if (!opened->hasFile()) {
        m_model->setStats({});
        m_chart->setBones({});
        m_summary->setText(tr("This character was not opened from a file: the reduction needs the file's "
                              "component types."));
        return;
    }
    OptimizeOptions options;
    options.mode = static_cast<OptimizeMode>(m_mode->currentData().toInt());
    const double distance = m_errorDistance->value();
    options.tolerances = OptimizeTolerances::fromLinear(m_tolerance->value(), distance);
    options.tolerances.rotation =
        OptimizeTolerances::rotationFromAngle(m_rotation->value() * std::numbers::pi / 180.0, distance);
    m_summary->setText(tr("Analysing…"));
    m_running = true;
    const std::uint64_t generation = m_generation;
    auto* watcher = new QFutureWatcher<Analysis>(this);
    connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, generation, opened] {
        watcher->deleteLater();
        m_running = false;
        // Dropped when the settings or the character changed meanwhile: a newer analysis is on its way.
        if (generation == m_generation && opened == m_document.opened()) {
            Analysis result = watcher->result();
            const ReductionTotals totals = result.stats.totals;
            // The errors with their units, per path: a rotation's is a displacement when an error distance is set.
            const bool rotationAsDistance = m_errorDistance->value() > 0.0;
            std::vector<TrackStats> allTracks;
            for (const ClipStats& clip : result.stats.clips)
                allTracks.insert(allTracks.end(), clip.tracks.begin(), clip.tracks.end());
            const QString maxErrors = QString::fromStdString(describeMaxErrors(allTracks, rotationAsDistance));
            m_model->setRotationErrorAsDistance(rotationAsDistance);
            m_model->setStats(std::move(result.stats));
            m_chart->setBones(std::move(result.largest));
            m_optimized = std::make_shared<const Character>(std::move(result.optimized));
            publishReduction();
            // Bytes are what the files hold: the input on disk and the optimized file exactly as it would be
            // written (core measureExportBytes serialises it in memory), not an estimate from key counts.
            QString text = tr("%1: %2 → %3 keys (%4 % saved); file %5 → %6 bytes (%7 % saved); "
                              "animation data %8 → %9 bytes; max error %10")
                               .arg(QLatin1String(toString(result.mode)))
                               .arg(totals.keysBefore)
                               .arg(totals.keysAfter)
                               .arg(totals.percentKeysSaved(), 0, 'f', 1)
                               .arg(result.fileBytesBefore)
                               .arg(result.fileBytesAfter)
                               .arg(result.fileBytesBefore
                                        ? 100.0 * (1.0 - double(result.fileBytesAfter) / double(result.fileBytesBefore))
                                        : 0.0,
                                    0, 'f', 1)
                               .arg(totals.bytesBefore)
                               .arg(totals.bytesAfter)
                               .arg(maxErrors);
            if (totals.fileKeysAfter != totals.keysAfter)
                text += tr("; the file stores %1 keys, where the reduced keys would cost more bytes")
                            .arg(totals.fileKeysAfter);
            if (!result.measureError.isEmpty())
                text += tr(" (file size not measured: %1)").arg(result.measureError);
            m_summary->setText(text);
        }
        if (m_rerun || generation != m_generation) {
            m_rerun = false;
            startAnalysis();
        }
    });
    watcher->setFuture(QtConcurrent::run([opened, options] {
        Analysis analysis;
        analysis.mode = options.mode;
        analysis.optimized = animationOf(opened->character);
        const std::vector<std::vector<int>> componentBytes = outputComponentBytes(opened->file, analysis.optimized);
        KeyframeOptimizer optimizer(options);
        analysis.stats = optimizer.optimizeCharacter(analysis.optimized, componentBytes);
        analysis.largest = largestBonesByKeys(analysis.stats, ReductionChart::kBones);
        const Result<void> measured = measureExportBytes(opened->file, analysis.optimized, analysis.stats);
        if (measured.ok()) {
            analysis.fileBytesBefore = analysis.stats.fileBytesBefore;
            analysis.fileBytesAfter = analysis.stats.fileBytesAfter;
        } else {
            analysis.measureError = printableText(QString::fromStdString(measured.error().toString()));
        }
        return analysis;
    }));
}

bool OptimizePanel::waitForAnalysis(int timeoutMs)
{
    QElapsedTimer clock;
    clock.start();
    while (m_running || m_debounce->isActive()) {
        if (clock.elapsed() > timeoutMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
    }
    return true;
}

bool OptimizePanel::writeOptimizedFile()
{
    if (!m_optimized && !m_running && !m_debounce->isActive())
        analyse();
    waitForAnalysis();
    const OpenedCharacterPtr opened = m_document.opened();
    if (!m_optimized || !opened)
        return false;
    const QFileInfo input(m_document.filePath());
    const QString suggestion =
        input.dir().filePath(input.completeBaseName() + QStringLiteral(".optimized.") + input.suffix().toLower());
    const QString path =
        m_interaction.askSaveFileName(tr("Write optimized file"), suggestion, tr("glTF characters (*.glb *.gltf)"));
    if (path.isEmpty())
        return false;
    std::vector<std::string> findings; // images embedded for another folder
    const Result<void> written = exportOptimizedDocument(opened->file, *m_optimized, path.toStdString(), {}, &findings);
    if (!written.ok()) {
        m_interaction.showError(tr("Could not write the optimized file"),
                                printableText(QString::fromStdString(written.error().toString())));
        return false;
    }
    QString summary = m_summary->text() +
                      tr("\nWritten to %1 (%2 bytes)")
                          .arg(printableText(QFileInfo(path).fileName()), QString::number(QFileInfo(path).size()));
    for (const std::string& finding : findings)
        summary += QLatin1Char('\n') + printableText(QString::fromStdString(finding));
    m_summary->setText(summary);
    return true;
}

} // namespace rigscope::ui
