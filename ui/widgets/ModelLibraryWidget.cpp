#include "widgets/ModelLibraryWidget.h"

#include <QFileDialog>
#include <QGridLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeView>
#include <QVBoxLayout>

#include "StudioSession.h"
#include "models/ClassTreeModel.h"

namespace visguide::ui {

ModelLibraryWidget::ModelLibraryWidget(StudioSession* session, QWidget* parent)
    : QWidget(parent), session_(session), model_(new ClassTreeModel(session, this)) {
    auto* layout = new QVBoxLayout(this);
    view_ = new QTreeView;
    view_->setObjectName("classTree");
    view_->setModel(model_);
    view_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    view_->setUniformRowHeights(true);
    view_->header()->setSectionResizeMode(QHeaderView::ResizeToContents);
    view_->expandAll();
    layout->addWidget(view_, 1);

    auto* row = new QGridLayout;
    rename_ = new QPushButton(tr("Rename"));
    rename_->setObjectName("renameClassButton");
    delete_ = new QPushButton(tr("Delete"));
    delete_->setObjectName("deleteClassButton");
    export_ = new QPushButton(tr("Export..."));
    export_->setObjectName("exportClassButton");
    import_ = new QPushButton(tr("Import..."));
    import_->setObjectName("importClassButton");
    // Two by two, so that the page fits a narrow dock.
    int i = 0;
    for (auto* b : {rename_, delete_, export_, import_}) {
        row->addWidget(b, i / 2, i % 2);
        ++i;
    }
    layout->addLayout(row);
    message_ = new QLabel;
    message_->setObjectName("libraryMessage");
    message_->setWordWrap(true);
    layout->addWidget(message_);

    connect(model_, &QAbstractItemModel::modelReset, view_, &QTreeView::expandAll);
    connect(rename_, &QPushButton::clicked, this, [this] {
        const QModelIndex idx = model_->indexOfClass(selectedClass());
        if (idx.isValid()) view_->edit(idx);
    });
    connect(delete_, &QPushButton::clicked, this, [this] {
        const QString name = selectedClass();
        if (name.isEmpty()) return showMessage(tr("Select a class to delete."), true);
        session_->deleteClass(name);
        showMessage(tr("Deleted \"%1\" (Edit > Undo brings it back).").arg(name), false);
    });
    connect(export_, &QPushButton::clicked, this, [this] {
        const QString name = selectedClass();
        if (name.isEmpty()) return showMessage(tr("Select a class to export."), true);
        const QString file = QFileDialog::getSaveFileName(this, tr("Export class"), name + ".json",
                                                          tr("VisGuide class (*.json)"));
        if (!file.isEmpty()) exportSelected(file);
    });
    connect(import_, &QPushButton::clicked, this, [this] {
        const QString file = QFileDialog::getOpenFileName(this, tr("Import class"), {},
                                                          tr("VisGuide class (*.json)"));
        if (!file.isEmpty()) importFile(file);
    });
    connect(session_, &StudioSession::message, this, [this](const QString& m) {
        if (isVisible()) message_->setText(m);
    });
}

QString ModelLibraryWidget::selectedClass() const {
    return model_->className(view_->currentIndex());
}

void ModelLibraryWidget::selectClass(const QString& name) {
    view_->setCurrentIndex(model_->indexOfClass(name));
}

bool ModelLibraryWidget::exportSelected(const QString& file) {
    QString error;
    const QString name = selectedClass();
    if (!session_->exportClass(name, file, &error)) {
        showMessage(error, true);
        return false;
    }
    showMessage(tr("Exported \"%1\" to %2 (Edit > Undo takes the export back).").arg(name, file),
                false);
    return true;
}

bool ModelLibraryWidget::importFile(const QString& file) {
    QString error;
    if (!session_->importClass(file, &error)) {
        showMessage(tr("Import failed: %1").arg(error), true);
        return false;
    }
    showMessage(tr("Imported %1.").arg(file), false);
    return true;
}

void ModelLibraryWidget::showMessage(const QString& text, bool error) {
    message_->setText(text);
    message_->setProperty("error", error);
    message_->setStyleSheet(error ? "color: #c00000;" : "color: #206020;");
}

}  // namespace visguide::ui
