// The View panel's extras of issue 18: walls coloured by force, the volumes' show switch, and
// the image-series export (numbered PNGs of the saved frames, a video of them by ffmpeg where it
// is on PATH). Kept apart from main_window.cpp: the logic is in image_series.hpp and
// scene_lines.hpp, this is the widgets and the loop over the frames.
#include <QCheckBox>
#include <QDir>
#include <QFileDialog>
#include <QGridLayout>
#include <QLabel>
#include <QLineEdit>
#include <QProcess>
#include <QPushButton>
#include <QSpinBox>
#include <QStandardPaths>
#include <QStatusBar>

#include "image_series.hpp"
#include "main_window.hpp"

namespace kiesel::gui {

void MainWindow::set_wall_force_coloring(bool on) { wall_force_->setChecked(on); }
void MainWindow::set_show_volumes(bool on) { show_volumes_->setChecked(on); }

QString MainWindow::ffmpeg_path() { return QStandardPaths::findExecutable("ffmpeg"); }

QString MainWindow::export_series(const QString& dir, double t0, double t1, int every, const QString& video) {
    if (!reader_ || reader_->frame_count() == 0) return "no results file with frames is open";
    const std::vector<std::size_t> frames = series_frames(reader_->times(), t0, t1, every);
    if (frames.empty()) return QString("no saved frame between %1 and %2 s").arg(t0).arg(t1);
    if (!QDir().mkpath(dir)) return "cannot make the folder " + dir;
    view_->set_interacting(false);  // every image in full detail
    QString error;
    for (std::size_t n = 0; n < frames.size() && error.isEmpty(); ++n) {
        try {
            show_frame(reader_->read_frame(frames[n]));
        } catch (const std::exception& e) {
            error = e.what();
            break;
        }
        const QString file = QDir(dir).filePath(QString::fromStdString(series_file_name(n)));
        if (!view_->grabFramebuffer().save(file)) error = "cannot write " + file;
    }
    show_frame_at_slider();  // back to the time the slider shows
    if (!error.isEmpty() || video.isEmpty()) return error;
    const QString ffmpeg = ffmpeg_path();
    if (ffmpeg.isEmpty()) return "ffmpeg is not on PATH: the images are in " + dir + ", no video";
    QStringList args;
    for (const std::string& a : ffmpeg_arguments(dir.toStdString(), 25, video.toStdString()))
        args << QString::fromStdString(a);
    QProcess p;
    p.start(ffmpeg, args);
    if (!p.waitForFinished(-1) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return "ffmpeg failed: " + QString::fromLocal8Bit(p.readAllStandardError()).trimmed();
    return {};
}

QWidget* MainWindow::build_series_row(QWidget* parent) {
    auto* box = new QWidget(parent);
    auto* g = new QGridLayout(box);
    g->setContentsMargins(0, 0, 0, 0);
    auto* from = new QLineEdit(box);
    auto* to = new QLineEdit(box);
    from->setPlaceholderText("first saved");
    to->setPlaceholderText("last saved");
    from->setToolTip("The first time of the series (s); empty: the file's first frame");
    to->setToolTip("The last time of the series (s); empty: the file's last frame");
    auto* every = new QSpinBox(box);
    every->setRange(1, 100000);
    every->setPrefix("every ");
    every->setToolTip("Every k-th saved frame between the two times");
    auto* video = new QCheckBox("video", box);
    video->setObjectName("series_video");
    if (ffmpeg_path().isEmpty()) {
        video->setEnabled(false);
        video->setToolTip("ffmpeg is not on PATH (apt-get install ffmpeg): only the images");
    } else {
        video->setToolTip("Also series.mp4 of the images (ffmpeg, H.264, 25 images a second)");
    }
    auto* go = new QPushButton("Export series...", box);
    g->addWidget(new QLabel("from", box), 0, 0);
    g->addWidget(from, 0, 1);
    g->addWidget(new QLabel("to", box), 0, 2);
    g->addWidget(to, 0, 3);
    g->addWidget(every, 1, 0, 1, 2);
    g->addWidget(video, 1, 2);
    g->addWidget(go, 1, 3);
    connect(go, &QPushButton::clicked, this, [this, from, to, every, video] {
        const QString dir = QFileDialog::getExistingDirectory(this, "Export the image series to");
        if (dir.isEmpty()) return;
        bool a = false, b = false;
        const double t0 = from->text().toDouble(&a), t1 = to->text().toDouble(&b);
        const QString error = export_series(dir, a ? t0 : -1e300, b ? t1 : 1e300, every->value(),
                                            video->isChecked() ? QDir(dir).filePath("series.mp4") : QString());
        statusBar()->showMessage(error.isEmpty() ? "series written to " + dir : error);
    });
    return box;
}

}  // namespace kiesel::gui
