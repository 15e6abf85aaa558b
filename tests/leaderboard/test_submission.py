"""Submission validation: schema errors and hostile archive members are refused before anything is written."""

from __future__ import annotations

import tarfile

import pytest

from leaderboard.errors import SubmissionError
from leaderboard.submission import extract_archive, pack_folder, parse_manifest

from .helpers import archive, folder, manifest, submission


def test_valid_archive_unpacks_and_parses(tmp_path):
    m = extract_archive(submission("good"), tmp_path / "out")
    assert m.name == "good" and m.policy == "agent:make_policy" and (tmp_path / "out" / "agent.py").is_file()


def test_folder_round_trips_through_pack(tmp_path):
    data = pack_folder(folder(tmp_path / "src", "folder-sub"))
    assert extract_archive(data, tmp_path / "out").name == "folder-sub"


@pytest.mark.parametrize(
    ("member", "why"),
    [("../evil.py", "'..'"), ("/etc/evil.py", "absolute"), ("a/../../evil.py", "'..'")],
)
def test_escaping_member_names_are_refused(tmp_path, member, why):
    data = archive({"submission.toml": manifest("x"), "agent.py": "", member: "boom"})
    with pytest.raises(SubmissionError, match=why):
        extract_archive(data, tmp_path / "out")
    assert not (tmp_path / "evil.py").exists()


@pytest.mark.parametrize("kind", [tarfile.SYMTYPE, tarfile.LNKTYPE, tarfile.CHRTYPE, tarfile.FIFOTYPE])
def test_links_and_devices_are_refused(tmp_path, kind):
    info = tarfile.TarInfo("special")
    info.type = kind
    info.linkname = "/etc/passwd"
    with pytest.raises(SubmissionError, match=r"link|device|FIFO"):
        extract_archive(archive({"submission.toml": manifest("x"), "agent.py": ""}, [info]), tmp_path / "out")


def test_unknown_key_and_bad_entry_are_named():
    with pytest.raises(SubmissionError, match=r"unknown key.*'polcy'"):
        parse_manifest(manifest("x") + 'polcy = "a:b"\n')
    with pytest.raises(SubmissionError, match="module:factory"):
        parse_manifest(manifest("x").replace("agent:make_policy", "agent.py"))


def test_not_an_archive_is_refused(tmp_path):
    with pytest.raises(SubmissionError, match=r"not a \.tar\.gz"):
        extract_archive(b"hello", tmp_path / "out")
