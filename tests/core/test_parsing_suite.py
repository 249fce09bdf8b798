"""The >= 100-command suite through the embedded lexicon parser: accuracy >= 95 %."""

from safe_teleop_eval.parsing import suite


def test_suite_accuracy_at_least_95_percent():
    data = suite.load()
    assert len(data["cases"]) >= 100
    tags = {t for c in data["cases"] for t in c.get("tags", [])}
    for needed in ("en", "es", "fr", "it", "ar", "synonym", "mishearing", "compound", "all",
                   "negation", "category", "dialogue"):
        assert needed in tags, needed
    result = suite.evaluate(data)
    listing = "\n".join("%r active=%s expected %s got %s" % (f["text"], f["active"],
                                                               f["expected"], f["got"])
                        for f in result["failures"])
    print("lexicon suite: %d/%d correct\n%s" % (result["correct"], result["cases"], listing))
    assert result["accuracy"] >= 0.95, listing
    for lang in ("es", "fr", "it", "ar"):
        tag = result["by_tag"][lang]
        assert tag["correct"] >= 0.9 * tag["cases"], (lang, tag, listing)
