"""One parameter file open in the workspace: its document, the baseline risky changes are judged against,
its findings, and whether it differs from what is on disk (or as read)."""

from __future__ import annotations

from pathlib import Path

from PySide6.QtCore import QObject, Signal

from app.findings import Finding, Severity, Text
from app.robot.params import charset
from app.robot.params.document import ParamDocument, UnencodableText
from app.robot.params.validate import validate

# What would end a value early: the comment marks and a line end (the document refuses them, in English).
_FORBIDDEN = (
    (";", Text("“;”", "“;”")),
    ("//", Text("“//”", "“//”")),
    ("\n", Text("a line end", "换行")),
    ("\r", Text("a line end", "换行")),
)


def copy_document(doc: ParamDocument) -> ParamDocument:
    """A document of its own with the same bytes (the original is never edited through the copy)."""
    return ParamDocument.from_bytes(doc.to_bytes(fix_length=False), doc.encoding)


class ParameterFileDocument(QObject):
    """`changed` after every edit, replace and save. `baseline` is the file as opened, as read from the
    controller or as last commissioned: the form marks changes against it as risky."""

    changed = Signal()

    def __init__(
        self,
        document: ParamDocument,
        title: str,
        path: Path | None = None,
        baseline: ParamDocument | None = None,
        parent: QObject | None = None,
    ) -> None:
        super().__init__(parent)
        self._take(document, path, title, baseline)

    def _take(
        self, document: ParamDocument, path: Path | None, title: str, baseline: ParamDocument | None
    ) -> None:
        self.document = document
        self.path = path
        self._title = title
        self.baseline = baseline if baseline is not None else copy_document(document)
        self._saved = document.to_bytes(fix_length=False)  # on disk, or as read
        self.findings: list[Finding] = validate(document)

    # --- the file as a whole -------------------------------------------------------------------------
    @property
    def title(self) -> str:
        return self.path.name if self.path is not None else self._title

    @property
    def unsaved(self) -> bool:
        return self.document.to_bytes(fix_length=False) != self._saved

    @property
    def has_errors(self) -> bool:
        return any(f.is_error for f in self.findings)

    def counts(self) -> tuple[int, int]:
        """(errors, warnings) among the findings."""
        errors = sum(1 for f in self.findings if f.severity is Severity.ERROR)
        return errors, len(self.findings) - errors

    # --- changes -------------------------------------------------------------------------------------
    def set_value(self, key: str, text: str) -> Text | None:
        """The form's edit: only that value's characters change (a listed key the file lacks is added).
        Returns why the value was refused (the document then unchanged), or None."""
        try:
            if self.document.get(key) is None:
                self.document.add(key, text)
            else:
                self.document.set(key, text)
        except ValueError as error:
            return self._refusal(key, text, error)
        self._revalidate()
        return None

    def set_raw_text(self, text: str) -> Text | None:
        """The raw view's edit: the whole text, lines left as they were kept byte for byte. Returns why it
        was refused (the document then unchanged), or None."""
        try:
            document = self.document.with_text(text)
        except UnencodableText as error:
            return Text(en=f"Not taken: {error.message.en}", zh=f"未采用：{error.message.zh}")
        if document.to_bytes(fix_length=False) == self.document.to_bytes(fix_length=False):
            return None
        self.document = document
        self._revalidate()
        return None

    def replace(
        self, document: ParamDocument, path: Path | None, title: str, baseline: ParamDocument | None = None
    ) -> None:
        """Another file in this tab (one read from the controller): as read, nothing unsaved."""
        self._take(document, path, title, baseline)
        self.changed.emit()

    def set_baseline(self, baseline: ParamDocument) -> None:
        """What the controller now holds (after commissioning): changes are judged against it from now on."""
        self.baseline = baseline
        self.changed.emit()

    def save(self, path: Path) -> None:
        """Atomically, the previous file kept as NAME.bak, the header's length corrected. OSError
        (ReadOnlyFile among them) leaves the file on disk and this document as they were."""
        self.document.save(path)
        self.path = path
        self._saved = self.document.to_bytes(fix_length=False)
        self._revalidate()  # the header's length may have been corrected

    def _revalidate(self) -> None:
        self.findings = validate(self.document)
        self.changed.emit()

    def _refusal(self, key: str, text: str, error: ValueError) -> Text:
        for bad, name in _FORBIDDEN:
            if bad in text:
                return Text(
                    en=f"{key}: a value cannot contain {name.en}", zh=f"{key}：数值中不能含有{name.zh}"
                )
        encoding = self.document.encoding
        try:
            text.encode(encoding)
        except UnicodeEncodeError:
            name = "GBK" if encoding == charset.GBK else "UTF-8"
            return Text(
                en=f"{key}: {text!r} cannot be written in {name}, this file's encoding",
                zh=f"{key}：{text!r} 无法以本文件的编码 {name} 写入",
            )
        return Text(en=f"{key}: not taken ({error})", zh=f"{key}：未采用（{error}）")
