#include "app/studio/window/AboutText.h"

#include <QApplication>
#include <QObject>

extern "C" {
#include <libavutil/avutil.h>
}

namespace twh::studio {

QString aboutText(const QString& glDescription) {
  const QString gl =
      glDescription.isEmpty() ? QObject::tr("not initialised yet") : glDescription.toHtmlEscaped();
  return QObject::tr("<b>TWH Studio</b> %1<br>Motion, speech and finger synthesis for the "
                     "Talking With Hands data.<br><br>"
                     "<table>"
                     "<tr><td>Qt</td><td>%2 (built with %3)</td></tr>"
                     "<tr><td>libtorch</td><td>%4</td></tr>"
                     "<tr><td>FFmpeg</td><td>%5</td></tr>"
                     "<tr><td>Assimp</td><td>%6 (built with)</td></tr>"
                     "<tr><td>OpenGL</td><td>%7</td></tr>"
                     "</table>")
      .arg(QApplication::applicationVersion().toHtmlEscaped(), QString::fromLatin1(qVersion()),
           QStringLiteral(QT_VERSION_STR), QStringLiteral(TWH_TORCH_VERSION),
           QString::fromLatin1(av_version_info()), QStringLiteral(TWH_ASSIMP_VERSION), gl);
}

} // namespace twh::studio
