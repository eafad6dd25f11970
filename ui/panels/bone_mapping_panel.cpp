#include "ui/panels/bone_mapping_panel.h"

#include "ui/commands/assign_bone_type.h"
#include "ui/commands/mirror_bone_mapping.h"
#include "ui/commands/remap_bones.h"
#include "ui/commands/revert_bone_to_auto.h"
#include "ui/delegates/bone_type_delegate.h"
#include "ui/document/character_document.h"
#include "ui/models/bone_filter_model.h"
#include "ui/models/bone_mapping_model.h"
#include "ui/models/findings_model.h"
#include "ui/models/mapping_review.h"
#include "ui/widgets/body_diagram.h"
#include "ui/widgets/second_tier_coverage.h"

#include <QAction>
#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <QCheckBox>
#include <QComboBox>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QPushButton>
#include <QScopedValueRollback>
#include <QSignalBlocker>
#include <QSplitter>
#include <QTabWidget>
#include <QTreeView>
#include <QVBoxLayout>

namespace rigscope::ui {

BoneMappingPanel::BoneMappingPanel(CharacterDocument& document, QWidget* parent) : QWidget(parent), m_document(document)
{
    // The review first: the models it feeds refresh on its signal, after it has recomputed.
    m_review = new MappingReview(document, this);
    m_model = new BoneMappingModel(document, *m_review, this);
    m_filter = new BoneFilterModel(this);
    m_filter->setSourceModel(m_model);
    m_findingsModel = new FindingsModel(document, *m_review, this);

    m_tree = new QTreeView(this);
    m_tree->setModel(m_filter);
    m_tree->setItemDelegateForColumn(BoneMappingModel::TypeColumn, new BoneTypeDelegate(document, m_tree));
    m_tree->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::SelectedClicked |
                            QAbstractItemView::EditKeyPressed);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_tree->setUniformRowHeights(true);
    m_tree->setIndentation(10); // rigs nest 10-20 levels deep: keep the names readable
    m_tree->setContextMenuPolicy(Qt::CustomContextMenu);
    // The Bone column takes all the room the others do not need: they get fixed widths fitted to their
    // longest content ("upper-arm-right", "0.00" or "hand"), not to their header labels. The Set column is
    // hidden: the Conf. column says "hand" for the artist's bones.
    QHeaderView* header = m_tree->header();
    header->setStretchLastSection(false);
    header->setMinimumSectionSize(24);
    header->setSectionResizeMode(BoneMappingModel::NameColumn, QHeaderView::Stretch);
    const QFontMetrics metrics = m_tree->fontMetrics();
    const int pad = 2 * metrics.averageCharWidth() + 4; // the item's text margins
    auto fixed = [&](int column, const QString& widest) {
        header->setSectionResizeMode(column, QHeaderView::Interactive);
        header->resizeSection(column, metrics.horizontalAdvance(widest) + pad);
    };
    fixed(BoneMappingModel::TypeColumn, QStringLiteral("upper-arm-right"));
    const QString number = QStringLiteral("0.00");
    fixed(BoneMappingModel::ConfidenceColumn,
          metrics.horizontalAdvance(tr("hand")) > metrics.horizontalAdvance(number) ? tr("hand") : number);
    m_tree->setColumnHidden(BoneMappingModel::ByHandColumn, true);
    m_tree->setMinimumWidth(300);

    m_algorithm = new QComboBox(this);
    m_algorithm->addItem(tr("smart"), int(MappingAlgorithm::Smart));
    m_algorithm->addItem(tr("meep (seed-compatible)"), int(MappingAlgorithm::Meep));
    m_algorithm->setToolTip(tr("Changing the algorithm re-maps the bones; bones set by hand keep their type."));
    m_useFileMapping = new QCheckBox(tr("File's mapping"), this);
    m_useFileMapping->setObjectName(QStringLiteral("useFileMapping"));
    m_useFileMapping->setChecked(true);
    m_useFileMapping->hide();
    m_mirror = new QPushButton(tr("Mirror L/R"), this);
    m_mirror->setToolTip(tr("Swap every left type with its right twin (for a mapper that read the sides "
                            "the wrong way round)"));
    m_buttons = new QHBoxLayout;

    m_banner = new QLabel(this);
    m_banner->setWordWrap(true);
    m_banner->setObjectName(QStringLiteral("seedMapperBanner"));
    m_banner->setStyleSheet(QStringLiteral("QLabel { background: #fff3cd; color: #5c4400; border: 1px solid #e0c060;"
                                           " padding: 4px; }"));
    m_banner->setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Minimum); // grows to its wrapped lines
    m_banner->hide();

    m_filterText = new QLineEdit(this);
    m_filterText->setPlaceholderText(tr("Filter bones or types…"));
    m_filterText->setClearButtonEnabled(true);
    m_filterStatus = new QComboBox(this);
    m_filterStatus->addItem(tr("All"), int(BoneFilterModel::Status::All));
    m_filterStatus->addItem(tr("Mapped"), int(BoneFilterModel::Status::Mapped));
    m_filterStatus->addItem(tr("Unmapped"), int(BoneFilterModel::Status::Unmapped));
    m_filterStatus->addItem(tr("Low confidence"), int(BoneFilterModel::Status::LowConfidence));
    m_filterStatus->addItem(tr("Rule broken"), int(BoneFilterModel::Status::Violation));
    m_showNamespaces = new QCheckBox(tr("Namespaces"), this);
    m_showNamespaces->setToolTip(tr("Show name prefixes such as mixamorig: (the tooltip always has the full name)"));

    m_missing = new QLabel(this);
    m_missing->setWordWrap(true);
    m_missing->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_findings = new QListView(this);
    m_findings->setModel(m_findingsModel);
    m_findings->setWordWrap(true);
    m_findings->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_body = new BodyDiagram(document, *m_review, this);
    m_secondTier = new SecondTierCoverage(*m_review, this);

    auto* top = new QHBoxLayout;
    top->addWidget(new QLabel(tr("Algorithm:"), this));
    top->addWidget(m_algorithm, 1);
    top->addWidget(m_useFileMapping);
    top->addWidget(m_mirror);
    auto* filterRow = new QHBoxLayout;
    filterRow->addWidget(m_filterText, 1);
    filterRow->addWidget(m_filterStatus);
    filterRow->addWidget(m_showNamespaces);
    auto* findingsBox = new QWidget(this);
    auto* findingsLayout = new QVBoxLayout(findingsBox);
    findingsLayout->setContentsMargins(0, 0, 0, 0);
    findingsLayout->addWidget(m_missing);
    findingsLayout->addWidget(m_secondTier);
    findingsLayout->addWidget(m_findings);
    auto* tabs = new QTabWidget(this);
    tabs->addTab(findingsBox, tr("Findings"));
    tabs->addTab(m_body, tr("Body"));
    auto* splitter = new QSplitter(Qt::Vertical, this);
    splitter->addWidget(m_tree);
    splitter->addWidget(tabs);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addLayout(top);
    layout->addWidget(m_banner);
    layout->addLayout(m_buttons);
    layout->addLayout(filterRow);
    layout->addWidget(splitter, 1);

    connect(m_algorithm, &QComboBox::activated, this, [this] {
        const auto algorithm = static_cast<MappingAlgorithm>(m_algorithm->currentData().toInt());
        if (!m_document.hasCharacter() || algorithm == m_document.mapping().algorithm)
            return;
        MappingRequest request = MappingRequest::of(m_document.mapping());
        request.algorithm = algorithm;
        remapInBackground(request);
    });
    connect(m_useFileMapping, &QCheckBox::toggled, this, [this](bool use) {
        if (!m_document.hasCharacter() || use == !m_document.mapping().declarationIgnored)
            return;
        MappingRequest request = MappingRequest::of(m_document.mapping());
        request.ignoreDeclaration = !use;
        remapInBackground(request);
    });
    connect(m_mirror, &QPushButton::clicked, this, &BoneMappingPanel::mirrorMapping);
    connect(m_filterText, &QLineEdit::textChanged, this, [this](const QString& text) {
        m_filter->setText(text);
        m_tree->expandAll();
    });
    connect(m_filterStatus, &QComboBox::currentIndexChanged, this, [this] {
        m_filter->setStatus(static_cast<BoneFilterModel::Status>(m_filterStatus->currentData().toInt()));
        m_tree->expandAll();
    });
    connect(m_showNamespaces, &QCheckBox::toggled, m_model, &BoneMappingModel::setNamespacesShown);
    connect(m_tree, &QWidget::customContextMenuRequested, this, &BoneMappingPanel::showContextMenu);
    connect(m_tree->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
            [this](const QModelIndex& current) {
                // A joint the filter hides stays selected in the document while the tree shows none.
                if (!m_followingDocument)
                    m_document.setSelectedJoint(BoneMappingModel::jointOfIndex(m_filter->mapToSource(current)));
            });
    connect(&m_document, &CharacterDocument::selectedJointChanged, this, &BoneMappingPanel::selectJointInTree);
    connect(&m_document, &CharacterDocument::characterChanged, this, [this] {
        syncFromDocument();
        m_tree->expandAll();
    });
    connect(&m_document, &CharacterDocument::mappingReset, this, &BoneMappingPanel::syncFromDocument);
    connect(m_review, &MappingReview::reviewed, this, [this] {
        updateMissing();
        updateBanner();
    });
    syncFromDocument();
    m_tree->expandAll();
}

void BoneMappingPanel::addActionButton(QAction* action, const QString& shortText)
{
    auto* button = new QPushButton(shortText, this);
    button->setToolTip(action->text().remove(QLatin1Char('&')));
    button->setEnabled(action->isEnabled());
    connect(button, &QPushButton::clicked, action, &QAction::trigger);
    connect(action, &QAction::changed, button, [button, action] { button->setEnabled(action->isEnabled()); });
    m_buttons->addWidget(button);
}

void BoneMappingPanel::revertJointToAuto(int joint)
{
    if (joint < 0 || joint >= m_document.jointCount())
        return;
    auto* command = new RevertBoneToAuto(m_document, joint);
    const BoneAssignment& now = m_document.mapping().bones[std::size_t(joint)];
    const BoneAssignment& after = command->result();
    if (now.type == after.type && !now.setByHand && now.confidence == after.confidence) {
        delete command; // already the mapper's answer: no empty undo step
        return;
    }
    m_document.undoStack()->push(command);
}

void BoneMappingPanel::clearJointType(int joint)
{
    if (joint < 0 || joint >= m_document.jointCount())
        return;
    const BoneAssignment& now = m_document.mapping().bones[std::size_t(joint)];
    if (!now.type && now.setByHand)
        return;
    m_document.undoStack()->push(new AssignBoneType(m_document, joint, std::nullopt));
}

void BoneMappingPanel::remapInBackground(const MappingRequest& request)
{
    if (!m_document.hasCharacter() || m_remapping) {
        syncFromDocument(); // the controls go back to the mapping in force
        return;
    }
    // The worker holds the opened character by shared pointer: it stays alive even if another file
    // replaces it meanwhile, and the pointer tells the result's character apart from the current one.
    const OpenedCharacterPtr opened = m_document.opened();
    m_remapping = true;
    m_algorithm->setEnabled(false);
    m_useFileMapping->setEnabled(false);
    auto* watcher = new QFutureWatcher<BoneMapping>(this);
    connect(watcher, &QFutureWatcher<BoneMapping>::finished, this, [this, watcher, opened] {
        watcher->deleteLater();
        m_remapping = false;
        if (m_document.opened() == opened)
            m_document.undoStack()->push(new RemapBones(m_document, watcher->result()));
        syncFromDocument(); // the controls show the mapping in force
    });
    watcher->setFuture(QtConcurrent::run([opened, request] { return opened->resolveMapping(request); }));
}

void BoneMappingPanel::mirrorMapping()
{
    if (m_document.jointCount() == 0)
        return;
    m_document.undoStack()->push(new MirrorBoneMapping(m_document)); // an obsolete (empty) one is dropped
}

void BoneMappingPanel::showContextMenu(const QPoint& position)
{
    const int joint = BoneMappingModel::jointOfIndex(m_filter->mapToSource(m_tree->indexAt(position)));
    if (joint < 0)
        return;
    const QString name = BoneMappingModel::withoutNamespace(m_document.jointLabel(joint));
    QMenu menu(this);
    QAction* revert =
        menu.addAction(tr("Revert %1 to Auto").arg(name), this, [this, joint] { revertJointToAuto(joint); });
    revert->setEnabled(m_document.mapping().bones[std::size_t(joint)].setByHand);
    menu.addAction(tr("Clear Type of %1").arg(name), this, [this, joint] { clearJointType(joint); });
    menu.addSeparator();
    menu.addAction(tr("Mirror Left/Right (All Bones)"), this, &BoneMappingPanel::mirrorMapping);
    menu.exec(m_tree->viewport()->mapToGlobal(position));
}

void BoneMappingPanel::syncFromDocument()
{
    const int found = m_algorithm->findData(int(m_document.mapping().algorithm));
    m_algorithm->setCurrentIndex(found < 0 ? 0 : found);
    m_algorithm->setEnabled(m_document.jointCount() > 0);
    const bool declares = m_document.hasCharacter() && !m_document.opened()->declaredMapping.empty();
    m_useFileMapping->setVisible(declares);
    m_useFileMapping->setEnabled(declares && m_document.jointCount() > 0);
    {
        const QSignalBlocker quiet(m_useFileMapping);
        m_useFileMapping->setChecked(!m_document.mapping().declarationIgnored);
    }
    if (declares)
        m_useFileMapping->setToolTip(
            tr("Use the bones this file declares (its %1, %n bones) and fill the rest with the mapper; "
               "clear to map from scratch.",
               nullptr, m_document.opened()->declaredMapping.declaredCount())
                .arg(QLatin1String(toString(m_document.opened()->declaredMapping.by))));
    m_mirror->setEnabled(m_document.jointCount() > 0);
    updateMissing();
    updateBanner();
}

void BoneMappingPanel::updateBanner()
{
    const bool seed = m_document.jointCount() > 0 && m_document.mapping().algorithm == MappingAlgorithm::Meep;
    m_banner->setVisible(seed);
    if (!seed)
        return;
    const int answers = m_review->mapperAnswerCount();
    const int broken = m_review->mapperViolationCount();
    m_banner->setText(tr("<b>meep</b> is the seed engine's name-only algorithm (edit distance between names and "
                         "type names; no hierarchy, sides or rest pose). <b>%1 of its %2 answers break side or "
                         "hierarchy rules.</b> Choose <i>smart</i> for a structural mapping.")
                          .arg(broken)
                          .arg(answers));
}

void BoneMappingPanel::updateMissing()
{
    if (m_document.jointCount() == 0) {
        m_missing->setText(m_document.hasCharacter() ? tr("This character has no skin to map.") : QString());
        return;
    }
    QStringList names;
    for (HumanoidBoneType type : m_document.mapping().missingTypes())
        names << QString::fromLatin1(toString(type).data(), qsizetype(toString(type).size()));
    const int broken = static_cast<int>(m_review->violations().size());
    QString text = names.isEmpty() ? tr("All 21 types are mapped.")
                                   : tr("Missing (%1): %2.").arg(names.size()).arg(names.join(QStringLiteral(", ")));
    if (broken > 0)
        text += QLatin1Char(' ') + tr("%n rule violation(s) in the findings.", nullptr, broken);
    m_missing->setText(text);
}

void BoneMappingPanel::selectJointInTree(int joint)
{
    const QModelIndex index = m_filter->mapFromSource(m_model->indexOfJoint(joint));
    if (index == m_tree->currentIndex())
        return;
    const QScopedValueRollback following(m_followingDocument, true);
    if (!index.isValid()) {
        m_tree->selectionModel()->clearSelection();
        m_tree->selectionModel()->setCurrentIndex(QModelIndex(), QItemSelectionModel::NoUpdate);
        return;
    }
    m_tree->selectionModel()->setCurrentIndex(index, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    m_tree->scrollTo(index);
}

} // namespace rigscope::ui
