#!/usr/bin/env python3
"""CITATION.cff against the Citation File Format 1.2.0 schema's rules for what it uses.

No Debian package validates CFF (cffconvert is not packaged), so the rules of the 1.2.0 schema
(citation-file-format.github.io/1.2.0/schema) are transcribed here for the objects a CITATION.cff
can hold: the keys each may have and must have, the type enums, the integer, DOI, URL and date
fields. Also: the software's version is the build's (CMakeLists.txt's project VERSION), and the
thesis is among the references under its title.

usage: citation_test.py CITATION.cff PROJECT_VERSION
"""
import re
import sys

import yaml

ROOT_KEYS = {
    "abstract", "authors", "cff-version", "commit", "contact", "date-released", "doi",
    "identifiers", "keywords", "license", "license-url", "message", "preferred-citation",
    "references", "repository", "repository-artifact", "repository-code", "title", "type", "url",
    "version",
}
ROOT_REQUIRED = {"authors", "cff-version", "message", "title"}
REFERENCE_KEYS = {
    "abbreviation", "abstract", "authors", "collection-doi", "collection-title", "collection-type",
    "commit", "conference", "contact", "copyright", "data-type", "database", "database-provider",
    "date-accessed", "date-downloaded", "date-published", "date-released", "department", "doi",
    "edition", "editors", "editors-series", "end", "entry", "filename", "format", "identifiers",
    "institution", "isbn", "issn", "issue", "issue-date", "issue-title", "journal", "keywords",
    "languages", "license", "license-url", "loc-end", "loc-start", "location", "medium", "month",
    "nihmsid", "notes", "number", "number-volumes", "pages", "patent-states", "pmcid", "publisher",
    "recipients", "repository", "repository-artifact", "repository-code", "scope", "section",
    "senders", "start", "status", "term", "thesis-type", "title", "translators", "type", "url",
    "version", "volume", "volume-title", "year", "year-original",
}
REFERENCE_REQUIRED = {"authors", "title", "type"}
REFERENCE_TYPES = {
    "art", "article", "audiovisual", "bill", "blog", "book", "catalogue", "conference-paper",
    "conference", "data", "database", "dictionary", "edited-work", "encyclopedia",
    "film-broadcast", "generic", "government-document", "grant", "hearing", "historical-work",
    "legal-case", "legal-rule", "magazine-article", "manual", "map", "multimedia", "music",
    "newspaper-article", "pamphlet", "patent", "personal-communication", "proceedings", "report",
    "serial", "slides", "software-code", "software-container", "software-executable",
    "software-virtual-machine", "software", "sound-recording", "standard", "statute", "thesis",
    "unpublished", "video", "website",
}
PERSON_KEYS = {
    "address", "affiliation", "alias", "city", "country", "email", "family-names", "fax",
    "given-names", "name-particle", "name-suffix", "orcid", "post-code", "region", "tel",
    "website",
}
ENTITY_KEYS = {
    "address", "alias", "city", "country", "date-end", "date-start", "email", "fax", "location",
    "name", "orcid", "post-code", "region", "tel", "website",
}
PERSON_LISTS = {"authors", "contact", "editors", "editors-series", "recipients", "senders",
                "translators"}
ENTITIES = {"conference", "database-provider", "institution", "location", "publisher"}
INTEGERS = {"end", "start", "loc-end", "loc-start", "month", "number-volumes", "pages", "volume",
            "year", "year-original"}
DOI = re.compile(r"^10\.\d{4,9}(\.\d+)?/[A-Za-z0-9:/_;\-\.\(\)\[\]\\]+$")
URL = re.compile(r"^(https|http|ftp|sftp)://.+")
DATE = re.compile(r"^[0-9]{4}-(0[1-9]|1[012])-(0[1-9]|[12][0-9]|3[01])$")
URL_KEYS = {"repository", "repository-artifact", "repository-code", "url", "license-url"}

problems = []


def problem(where, what):
    problems.append(f"{where}: {what}")


def nonempty_string(where, v):
    if not isinstance(v, str) or not v:
        problem(where, f"must be a non-empty string, not {v!r}")


def check_party(where, p):
    if not isinstance(p, dict) or not p:
        problem(where, "must be a person or an entity (a mapping)")
        return
    keys = set(p)
    if "name" in keys and keys <= ENTITY_KEYS:
        pass
    elif keys <= PERSON_KEYS:
        pass
    else:
        problem(where, f"neither a person nor an entity: keys {sorted(keys)}")
    for k, v in p.items():
        if k in ("date-start", "date-end"):
            if not DATE.match(str(v)):
                problem(f"{where}.{k}", f"not a date: {v!r}")
        elif k != "post-code":
            nonempty_string(f"{where}.{k}", v)


def check_parties(where, items):
    if not isinstance(items, list) or not items:
        problem(where, "must be a non-empty list")
        return
    for i, p in enumerate(items):
        check_party(f"{where}[{i}]", p)
    if len({yaml.safe_dump(p, sort_keys=True) for p in items}) != len(items):
        problem(where, "items must be unique")


def check_fields(where, obj, allowed):
    for k, v in obj.items():
        at = f"{where}.{k}" if where else k
        if k not in allowed:
            problem(at, "is not a key of this object in CFF 1.2.0")
        elif k in PERSON_LISTS:
            check_parties(at, v)
        elif k in ENTITIES:
            check_party(at, v)
        elif k in INTEGERS:
            if not isinstance(v, int) or isinstance(v, bool):
                problem(at, f"must be an integer, not {v!r}")
        elif k in ("doi", "collection-doi"):
            if not isinstance(v, str) or not DOI.match(v):
                problem(at, f"not a DOI: {v!r}")
        elif k in URL_KEYS:
            if not isinstance(v, str) or not URL.match(v):
                problem(at, f"not a URL: {v!r}")
        elif k.startswith("date-"):
            if not DATE.match(str(v)):
                problem(at, f"not a date: {v!r}")
        elif k == "keywords":
            if not isinstance(v, list) or not v:
                problem(at, "must be a non-empty list")
            else:
                for i, w in enumerate(v):
                    nonempty_string(f"{at}[{i}]", w)
        elif k == "version":
            if not (isinstance(v, str) and v) and not isinstance(v, (int, float)):
                problem(at, f"must be a string or a number, not {v!r}")
        elif k in ("references", "preferred-citation", "identifiers", "license"):
            pass  # checked below or not used
        else:
            nonempty_string(at, v)


def check_reference(where, r):
    if not isinstance(r, dict):
        problem(where, "must be a mapping")
        return
    for k in sorted(REFERENCE_REQUIRED - set(r)):
        problem(where, f"lacks the required key {k}")
    check_fields(where, r, REFERENCE_KEYS)
    if r.get("type") not in REFERENCE_TYPES:
        problem(f"{where}.type", f"not a reference type of CFF 1.2.0: {r.get('type')!r}")


def main():
    path, version = sys.argv[1], sys.argv[2]
    with open(path, encoding="utf-8") as f:
        cff = yaml.safe_load(f)
    if not isinstance(cff, dict):
        problem(path, "is not a mapping")
    else:
        for k in sorted(ROOT_REQUIRED - set(cff)):
            problem(path, f"lacks the required key {k}")
        if cff.get("cff-version") != "1.2.0":
            problem("cff-version", f"must be the string 1.2.0, not {cff.get('cff-version')!r}")
        if cff.get("type", "software") not in ("software", "dataset"):
            problem("type", f"must be software or dataset, not {cff.get('type')!r}")
        check_fields("", cff, ROOT_KEYS)
        refs = cff.get("references", [])
        if not isinstance(refs, list) or not refs:
            problem("references", "must be a non-empty list")
            refs = []
        for i, r in enumerate(refs):
            check_reference(f"references[{i}]", r)
        if "preferred-citation" in cff:
            check_reference("preferred-citation", cff["preferred-citation"])
        if str(cff.get("version")) != version:
            problem("version", f"{cff.get('version')!r} is not the build's version {version}")
        theses = [r for r in refs if isinstance(r, dict) and r.get("type") == "thesis"]
        if not any(r.get("title", "").startswith("Standing Still Is Not An Option") for r in theses):
            problem("references", "the thesis (type thesis, 'Standing Still Is Not An Option...') is missing")
    for p in problems:
        print(f"CITATION.cff: {p}")
    if problems:
        return 1
    print("CITATION.cff: valid for the CFF 1.2.0 rules checked")
    return 0


if __name__ == "__main__":
    sys.exit(main())
