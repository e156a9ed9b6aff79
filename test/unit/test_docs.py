"""The docs: a README a newcomer reads in five minutes, every reference page linked from
it, no link to nothing, and the history (commit hashes) only in CHANGELOG.rst."""
import glob
import os
import re

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LINK = re.compile(r'\]\(([^)#\s]+)(#[^)]*)?\)')


def _read(path):
    with open(path) as f:
        return f.read()


def test_the_readme_is_short_and_links_every_doc_page():
    text = _read(os.path.join(ROOT, 'README.md'))
    assert len(text.splitlines()) <= 250
    linked = {os.path.normpath(m.group(1)) for m in LINK.finditer(text)}
    pages = {os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, 'doc', '*.md'))}
    assert pages, 'no doc pages'
    assert not pages - linked, 'not linked from README.md: %s' % sorted(pages - linked)
    assert 'CHANGELOG.rst' in linked


def test_every_relative_link_of_the_docs_exists():
    for path in [os.path.join(ROOT, 'README.md')] + glob.glob(os.path.join(ROOT, 'doc', '*.md')):
        for m in LINK.finditer(_read(path)):
            target = m.group(1)
            if re.match(r'[a-z]+:', target):
                continue                                   # http(s):, mailto:
            full = os.path.normpath(os.path.join(os.path.dirname(path), target))
            assert os.path.exists(full), '%s links to %s, which does not exist' % (
                os.path.relpath(path, ROOT), target)


def test_no_commit_hash_outside_the_changelog():
    hashes = set()
    for path in [os.path.join(ROOT, 'README.md')] + glob.glob(os.path.join(ROOT, 'doc', '*.md')):
        for word in re.findall(r'\b[0-9a-f]{7,40}\b', _read(path)):
            if re.search('[a-f]', word) and re.search('[0-9]', word):
                hashes.add((os.path.relpath(path, ROOT), word))
    assert not hashes, 'commit hashes belong in CHANGELOG.rst: %s' % sorted(hashes)
