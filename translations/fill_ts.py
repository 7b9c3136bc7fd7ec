#!/usr/bin/env python3
"""Fill unfinished entries of Qt .ts files from a translation table.

    translations/fill_ts.py TABLE.json translations/evmc_*.ts

TABLE.json is a list of {"context": ..., "source": ..., "de": ..., "fr": ..., "ja": ..., "zh_CN": ...};
a plural ("numerus") entry gives a list of forms per language (de, fr: singular, plural; ja, zh_CN:
one form). "context" may be omitted to match the source in any context. Only entries that are
still unfinished are touched; the file's language comes from its <TS language="..."> attribute.
Prints what it filled and what is still missing.
"""
import html
import json
import re
import sys


def esc(text):
    return text.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;").replace('"', "&quot;").replace("'", "&apos;")


def main():
    table = json.load(open(sys.argv[1], encoding="utf-8"))
    by_key = {(e.get("context"), e["source"]): e for e in table}
    for path in sys.argv[2:]:
        text = open(path, encoding="utf-8").read()
        lang = re.search(r'<TS[^>]*language="([^"]+)"', text).group(1)
        filled = missing = 0

        def fill_context(cm):
            nonlocal filled, missing
            block = cm.group(0)
            name = html.unescape(re.search(r"<name>(.*?)</name>", block, re.S).group(1))

            def fill_message(mm):
                nonlocal filled, missing
                msg = mm.group(0)
                if 'type="unfinished"' not in msg:
                    return msg
                source = html.unescape(re.search(r"<source>(.*?)</source>", msg, re.S).group(1))
                entry = by_key.get((name, source)) or by_key.get((None, source))
                value = entry.get(lang) if entry else None
                if not value:
                    missing += 1
                    return msg
                if 'numerus="yes"' in msg:
                    forms = value if isinstance(value, list) else [value]
                    body = "".join(f"\n            <numerusform>{esc(f)}</numerusform>" for f in forms) + "\n        "
                else:
                    body = esc(value)
                filled += 1
                return re.sub(r'<translation type="unfinished"[^>]*?(/>|>.*?</translation>)',
                              lambda _: f"<translation>{body}</translation>", msg, flags=re.S)

            return re.sub(r"<message[^>]*>.*?</message>", fill_message, block, flags=re.S)

        text = re.sub(r"<context>.*?</context>", fill_context, text, flags=re.S)
        open(path, "w", encoding="utf-8").write(text)
        print(f"{path}: filled {filled}, still unfinished {missing}")


if __name__ == "__main__":
    main()
