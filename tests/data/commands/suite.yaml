# The command suite of the parser: transcript (+ dialogue state) -> expected {enable, disable}.
# Compared as sets (order is not part of the meaning). Used by tests/core/test_parsing_suite.py
# and `safe-teleop bench pipeline --stage parse`.
# Fields: text; active (names avoided now, oldest first; default []); last (what the previous
# command referred to, for "it"; default []); enable/disable (expected); tags.
objects:
  - {name: ketchup, description: red sauce bottle}
  - {name: mustard, description: yellow sauce bottle}
  - {name: yellow box}
  - {name: gray box}
  - {name: drill, description: yellow power tool}
  - {name: mug, description: blue coffee cup}
  - {name: banana}
cases:
  # --- English, plain ---
  - {text: "avoid the ketchup", enable: [ketchup], disable: [], tags: [en]}
  - {text: "avoid the mustard", enable: [mustard], disable: [], tags: [en]}
  - {text: "avoid the yellow box", enable: [yellow box], disable: [], tags: [en]}
  - {text: "please avoid the gray box", enable: [gray box], disable: [], tags: [en]}
  - {text: "add the drill", enable: [drill], disable: [], tags: [en]}
  - {text: "watch out for the mug", enable: [mug], disable: [], tags: [en]}
  - {text: "be careful with the banana", enable: [banana], disable: [], tags: [en]}
  - {text: "keep away from the ketchup", enable: [ketchup], disable: [], tags: [en]}
  - {text: "remove the ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [en]}
  - {text: "remove the gray box", active: [gray box], enable: [], disable: [gray box], tags: [en]}
  - {text: "forget the mug", active: [mug], enable: [], disable: [mug], tags: [en]}
  - {text: "ignore the drill", active: [drill], enable: [], disable: [drill], tags: [en]}
  - {text: "stop avoiding the gray box", active: [gray box], enable: [], disable: [gray box], tags: [en, stop]}
  - {text: "stop avoiding the mustard", active: [mustard, ketchup], enable: [], disable: [mustard], tags: [en, stop]}
  - {text: "you can stop avoiding the banana now", active: [banana], enable: [], disable: [banana], tags: [en, stop]}
  - {text: "stop", active: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [en, stop, all]}
  - {text: "Avoid the Ketchup!", enable: [ketchup], disable: [], tags: [en]}
  - {text: "ketchup", enable: [ketchup], disable: [], tags: [en]}
  - {text: "avoid the clear bottle", enable: [clear bottle], disable: [], tags: [en, new]}
  # --- new objects, kept as spoken ---
  - {text: "avoid the blue bowl", enable: [blue bowl], disable: [], tags: [en, new]}
  - {text: "avoid the laptop", enable: [laptop], disable: [], tags: [en, new]}
  - {text: "avoid the red box", enable: [red box], disable: [], tags: [en, new]}
  - {text: "remove the blue bowl", active: [blue bowl], enable: [], disable: [blue bowl], tags: [en, new]}
  - {text: "evita la lámpara", enable: [lámpara], disable: [], tags: [es, new]}
  # --- synonyms, descriptions, categories ---
  - {text: "avoid the red sauce", enable: [ketchup], disable: [], tags: [en, synonym]}
  - {text: "avoid the tomato sauce", enable: [ketchup], disable: [], tags: [en, synonym]}
  - {text: "avoid the yellow sauce", enable: [mustard], disable: [], tags: [en, synonym]}
  - {text: "avoid the catsup", enable: [ketchup], disable: [], tags: [en, synonym]}
  - {text: "avoid the yellow tool", enable: [drill], disable: [], tags: [en, synonym]}
  - {text: "avoid the power tool", enable: [drill], disable: [], tags: [en, synonym]}
  - {text: "avoid the coffee cup", enable: [mug], disable: [], tags: [en, synonym]}
  - {text: "avoid the cup", enable: [mug], disable: [], tags: [en, synonym]}
  - {text: "avoid the red bottle", enable: [ketchup], disable: [], tags: [en, synonym]}
  - {text: "avoid the big red bottle", enable: [ketchup], disable: [], tags: [en, synonym]}
  - {text: "avoid the sauces", enable: [ketchup, mustard], disable: [], tags: [en, category]}
  - {text: "avoid both sauces", enable: [ketchup, mustard], disable: [], tags: [en, category]}
  - {text: "avoid both boxes", enable: [yellow box, gray box], disable: [], tags: [en, category]}
  - {text: "avoid the boxes", enable: [yellow box, gray box], disable: [], tags: [en, category]}
  - {text: "avoid all the boxes", enable: [yellow box, gray box], disable: [], tags: [en, category, all]}
  - {text: "remove the sauces", active: [ketchup, mustard, drill], enable: [], disable: [ketchup, mustard], tags: [en, category]}
  - {text: "remove the boxes", active: [yellow box, gray box, mug], enable: [], disable: [yellow box, gray box], tags: [en, category]}
  - {text: "avoid the bottles", enable: [ketchup, mustard], disable: [], tags: [en, category]}
  - {text: "avoid the tools", enable: [drill], disable: [], tags: [en, category]}
  - {text: "avoid the fruit", enable: [banana], disable: [], tags: [en, category]}
  - {text: "avoid the condiments", enable: [ketchup, mustard], disable: [], tags: [en, category]}
  - {text: "avoid the yellow one", enable: [yellow box], disable: [], tags: [en]}
  - {text: "remove the box", active: [gray box], enable: [], disable: [gray box], tags: [en, dialogue]}
  - {text: "avoid the box", active: [gray box], enable: [yellow box], disable: [], tags: [en, dialogue]}
  # --- mishearings ---
  - {text: "avoid the monster", enable: [mustard], disable: [], tags: [en, mishearing]}
  - {text: "remove the monster", active: [mustard], enable: [], disable: [mustard], tags: [en, mishearing]}
  - {text: "avoid the catch up", enable: [ketchup], disable: [], tags: [en, mishearing]}
  - {text: "avoid the ketchum", enable: [ketchup], disable: [], tags: [en, mishearing]}
  - {text: "avoid the mastered", enable: [mustard], disable: [], tags: [en, mishearing]}
  - {text: "avoid the yellow bugs", enable: [yellow box], disable: [], tags: [en, mishearing]}
  - {text: "avoid the gray fox", enable: [gray box], disable: [], tags: [en, mishearing]}
  - {text: "avoid the grey box", enable: [gray box], disable: [], tags: [en, mishearing]}
  - {text: "avoid the bananas", enable: [banana], disable: [], tags: [en, mishearing]}
  - {text: "avoid the drills", enable: [drill], disable: [], tags: [en, mishearing]}
  - {text: "a void the ketchup", enable: [ketchup], disable: [], tags: [en, mishearing]}
  - {text: "avoid the mustard and the catch up", enable: [mustard, ketchup], disable: [], tags: [en, mishearing, compound]}
  - {text: "remove the mug and the banan", active: [mug, banana], enable: [], disable: [mug, banana], tags: [en, mishearing]}
  # --- compound ---
  - {text: "avoid the ketchup and the mustard", enable: [ketchup, mustard], disable: [], tags: [en, compound]}
  - {text: "avoid the ketchup and remove the mustard", active: [mustard], enable: [ketchup], disable: [mustard], tags: [en, compound]}
  - {text: "avoid the drill, the mug and the banana", enable: [drill, mug, banana], disable: [], tags: [en, compound]}
  - {text: "avoid ketchup mustard", enable: [ketchup, mustard], disable: [], tags: [en, compound]}
  - {text: "remove the yellow box then avoid the gray box", active: [yellow box], enable: [gray box], disable: [yellow box], tags: [en, compound]}
  - {text: "add the mug and also the drill", enable: [mug, drill], disable: [], tags: [en, compound]}
  - {text: "stop avoiding the ketchup and avoid the banana", active: [ketchup], enable: [banana], disable: [ketchup], tags: [en, compound, stop]}
  - {text: "avoid the ketchup but remove the mug", active: [mug], enable: [ketchup], disable: [mug], tags: [en, compound]}
  # --- all ---
  - {text: "avoid everything", enable: [ketchup, mustard, yellow box, gray box, drill, mug, banana], disable: [], tags: [en, all]}
  - {text: "avoid all objects", enable: [ketchup, mustard, yellow box, gray box, drill, mug, banana], disable: [], tags: [en, all]}
  - {text: "remove all", active: [ketchup, drill], enable: [], disable: [ketchup, drill], tags: [en, all]}
  - {text: "remove everything", active: [mug], enable: [], disable: [mug], tags: [en, all]}
  - {text: "stop avoiding everything", active: [banana, gray box], enable: [], disable: [banana, gray box], tags: [en, all, stop]}
  - {text: "remove all of them", active: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [en, all]}
  - {text: "avoid everything except the mustard", enable: [ketchup, yellow box, gray box, drill, mug, banana], disable: [], tags: [en, all, negation]}
  - {text: "remove everything but the ketchup", active: [ketchup, mug, drill], enable: [], disable: [mug, drill], tags: [en, all, negation]}
  # --- negation ---
  - {text: "don't avoid the ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [en, negation]}
  - {text: "do not avoid the mug anymore", active: [mug], enable: [], disable: [mug], tags: [en, negation]}
  - {text: "no longer avoid the drill", active: [drill], enable: [], disable: [drill], tags: [en, negation]}
  - {text: "avoid the ketchup but not the mustard", active: [mustard], enable: [ketchup], disable: [mustard], tags: [en, negation]}
  - {text: "avoid the sauces but not the mustard", enable: [ketchup], disable: [], tags: [en, negation, category]}
  - {text: "don't remove the banana", active: [banana], enable: [banana], disable: [], tags: [en, negation]}
  - {text: "don't touch the drill", enable: [drill], disable: [], tags: [en, negation]}
  # --- dialogue state ---
  - {text: "remove it", active: [ketchup], enable: [], disable: [ketchup], tags: [en, dialogue]}
  - {text: "remove it", active: [ketchup, mug], last: [mug], enable: [], disable: [mug], tags: [en, dialogue]}
  - {text: "remove them", active: [ketchup, mustard, mug], last: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [en, dialogue]}
  - {text: "stop avoiding it", active: [drill], enable: [], disable: [drill], tags: [en, dialogue, stop]}
  - {text: "avoid it again", active: [], last: [banana], enable: [banana], disable: [], tags: [en, dialogue]}
  - {text: "avoid the ketchup and remove it", active: [], enable: [], disable: [ketchup], tags: [en, dialogue, compound]}
  # --- Spanish ---
  - {text: "evita el ketchup", enable: [ketchup], disable: [], tags: [es]}
  - {text: "evita la mostaza", enable: [mustard], disable: [], tags: [es]}
  - {text: "evita la caja amarilla", enable: [yellow box], disable: [], tags: [es]}
  - {text: "quita la caja gris", active: [gray box], enable: [], disable: [gray box], tags: [es]}
  - {text: "elimina el taladro", active: [drill], enable: [], disable: [drill], tags: [es]}
  - {text: "deja de evitar la mostaza", active: [mustard], enable: [], disable: [mustard], tags: [es, stop]}
  - {text: "evita la salsa roja", enable: [ketchup], disable: [], tags: [es, synonym]}
  - {text: "evita las salsas", enable: [ketchup, mustard], disable: [], tags: [es, category]}
  - {text: "evita las dos cajas", enable: [yellow box, gray box], disable: [], tags: [es, category]}
  - {text: "evita el ketchup y la mostaza", enable: [ketchup, mustard], disable: [], tags: [es, compound]}
  - {text: "quita todo", active: [ketchup, mug], enable: [], disable: [ketchup, mug], tags: [es, all]}
  - {text: "evita todo menos el ketchup", enable: [mustard, yellow box, gray box, drill, mug, banana], disable: [], tags: [es, all, negation]}
  - {text: "no evites la taza", active: [mug], enable: [], disable: [mug], tags: [es, negation]}
  - {text: "quítalo", active: [banana], enable: [], disable: [banana], tags: [es, dialogue]}
  - {text: "añade el plátano", enable: [banana], disable: [], tags: [es]}
  # --- French ---
  - {text: "évite le ketchup", enable: [ketchup], disable: [], tags: [fr]}
  - {text: "évite la moutarde", enable: [mustard], disable: [], tags: [fr]}
  - {text: "évite la boîte jaune", enable: [yellow box], disable: [], tags: [fr]}
  - {text: "enlève la boîte grise", active: [gray box], enable: [], disable: [gray box], tags: [fr]}
  - {text: "retire la perceuse", active: [drill], enable: [], disable: [drill], tags: [fr]}
  - {text: "arrête d'éviter la tasse", active: [mug], enable: [], disable: [mug], tags: [fr, stop]}
  - {text: "n'évite plus la moutarde", active: [mustard], enable: [], disable: [mustard], tags: [fr, negation]}
  - {text: "évite pas la banane", active: [banana], enable: [], disable: [banana], tags: [fr, negation]}
  - {text: "évite les sauces", enable: [ketchup, mustard], disable: [], tags: [fr, category]}
  - {text: "évite les deux boîtes", enable: [yellow box, gray box], disable: [], tags: [fr, category]}
  - {text: "évite le ketchup et la moutarde", enable: [ketchup, mustard], disable: [], tags: [fr, compound]}
  - {text: "enlève tout", active: [ketchup, drill], enable: [], disable: [ketchup, drill], tags: [fr, all]}
  - {text: "évite tout sauf la banane", enable: [ketchup, mustard, yellow box, gray box, drill, mug], disable: [], tags: [fr, all, negation]}
  - {text: "enlève-le", active: [mug], enable: [], disable: [mug], tags: [fr, dialogue]}
  - {text: "évite la sauce rouge", enable: [ketchup], disable: [], tags: [fr, synonym]}
  # --- Italian ---
  - {text: "evita il ketchup", enable: [ketchup], disable: [], tags: [it]}
  - {text: "evita la senape", enable: [mustard], disable: [], tags: [it]}
  - {text: "evita la scatola gialla", enable: [yellow box], disable: [], tags: [it]}
  - {text: "rimuovi la scatola grigia", active: [gray box], enable: [], disable: [gray box], tags: [it]}
  - {text: "togli il trapano", active: [drill], enable: [], disable: [drill], tags: [it]}
  - {text: "smetti di evitare la tazza", active: [mug], enable: [], disable: [mug], tags: [it, stop]}
  - {text: "non evitare più la senape", active: [mustard], enable: [], disable: [mustard], tags: [it, negation]}
  - {text: "evita le salse", enable: [ketchup, mustard], disable: [], tags: [it, category]}
  - {text: "evita entrambe le scatole", enable: [yellow box, gray box], disable: [], tags: [it, category]}
  - {text: "evita il ketchup e la senape", enable: [ketchup, mustard], disable: [], tags: [it, compound]}
  - {text: "rimuovi tutto", active: [banana, mug], enable: [], disable: [banana, mug], tags: [it, all]}
  - {text: "evita tutto tranne la banana", enable: [ketchup, mustard, yellow box, gray box, drill, mug], disable: [], tags: [it, all, negation]}
  - {text: "aggiungi la salsa rossa", enable: [ketchup], disable: [], tags: [it, synonym]}
  - {text: "toglilo", active: [drill], enable: [], disable: [drill], tags: [it, dialogue]}
  # --- Arabic ---
  - {text: "تجنب الكاتشب", enable: [ketchup], disable: [], tags: [ar]}
  - {text: "تجنب الخردل", enable: [mustard], disable: [], tags: [ar]}
  - {text: "تجنب الصندوق الأصفر", enable: [yellow box], disable: [], tags: [ar]}
  - {text: "أزل الصندوق الرمادي", active: [gray box], enable: [], disable: [gray box], tags: [ar]}
  - {text: "احذف المثقاب", active: [drill], enable: [], disable: [drill], tags: [ar]}
  - {text: "توقف عن تجنب الكوب", active: [mug], enable: [], disable: [mug], tags: [ar, stop]}
  - {text: "لا تتجنب الموز", active: [banana], enable: [], disable: [banana], tags: [ar, negation]}
  - {text: "تجنب الكاتشب والخردل", enable: [ketchup, mustard], disable: [], tags: [ar, compound]}
  - {text: "تجنب الصلصة الحمراء", enable: [ketchup], disable: [], tags: [ar, synonym]}
  - {text: "أزل كل شيء", active: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [ar, all]}
  - {text: "تجنب الصلصات", enable: [ketchup, mustard], disable: [], tags: [ar, category]}
  - {text: "أضف الكوب", enable: [mug], disable: [], tags: [ar]}
  # --- edge cases ---
  - {text: "", enable: [], disable: [], tags: [edge]}
  - {text: "uh", enable: [], disable: [], tags: [edge]}
  - {text: "remove the ketchup", active: [], enable: [], disable: [ketchup], tags: [edge]}
  - {text: "avoid the ketchup, the ketchup", enable: [ketchup], disable: [], tags: [edge]}
  - {text: "um avoid the er mustard", enable: [mustard], disable: [], tags: [edge]}
  # --- written after the parser, not tuned on ---
  - {text: "could you please avoid the mustard bottle", enable: [mustard], disable: [], tags: [en, synonym]}
  - {text: "avoid the musterd", enable: [mustard], disable: [], tags: [en, mishearing]}
  - {text: "remove the ketch up", active: [ketchup], enable: [], disable: [ketchup], tags: [en, mishearing]}
  - {text: "avoid the gray box and the yellow one", enable: [gray box, yellow box], disable: [], tags: [en, compound]}
  - {text: "evita la botella de ketchup", enable: [ketchup], disable: [], tags: [es, synonym]}
  - {text: "keep clear of the drill", enable: [drill], disable: [], tags: [en]}
  - {text: "mind the mug", enable: [mug], disable: [], tags: [en]}
  - {text: "avoid the bananas and the mugs", enable: [banana, mug], disable: [], tags: [en, compound]}
  - {text: "get rid of the ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [en]}
  - {text: "take the mustard off the list", active: [mustard], enable: [], disable: [mustard], tags: [en]}
  - {text: "avoid the yellow box too", active: [gray box], enable: [yellow box], disable: [], tags: [en]}
  - {text: "supprime la moutarde et évite le ketchup", active: [mustard], enable: [ketchup], disable: [mustard], tags: [fr, compound]}
  - {text: "evita anche il trapano", enable: [drill], disable: [], tags: [it]}
  - {text: "تجنب كل شيء", enable: [ketchup, mustard, yellow box, gray box, drill, mug, banana], disable: [], tags: [ar, all]}
  - {text: "ya no evites el ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [es, negation]}
  # --- written after a second look, then handled ---
  - {text: "avoid the mustard jar", enable: [mustard], disable: [], tags: [en, synonym]}
  - {text: "please be careful around the drill", enable: [drill], disable: [], tags: [en]}
  - {text: "watch the banana", enable: [banana], disable: [], tags: [en]}
  - {text: "the ketchup too", active: [mustard], enable: [ketchup], disable: [], tags: [en]}
  - {text: "avoid that yellow thing", enable: [yellow box], disable: [], tags: [en]}
  - {text: "stop avoiding all the boxes", active: [yellow box, gray box, mug], enable: [], disable: [yellow box, gray box], tags: [en, stop, category, all]}
  - {text: "you can forget about the mustard", active: [mustard], enable: [], disable: [mustard], tags: [en]}
  - {text: "i no longer need to avoid the ketchup", active: [ketchup], enable: [], disable: [ketchup], tags: [en, negation]}
  - {text: "avoid the ketchup, not the mustard", active: [mustard], enable: [ketchup], disable: [mustard], tags: [en, negation]}
  - {text: "Avoid the yellow box. Remove the gray box.", active: [gray box], enable: [yellow box], disable: [gray box], tags: [en, compound]}
  - {text: "evita también la caja gris", enable: [gray box], disable: [], tags: [es]}
  - {text: "enlève toutes les boîtes", active: [yellow box, gray box], enable: [], disable: [yellow box, gray box], tags: [fr, all, category]}
  - {text: "rimuovi entrambe le salse", active: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [it, category]}
  - {text: "أزل الكاتشب والخردل", active: [ketchup, mustard], enable: [], disable: [ketchup, mustard], tags: [ar, compound]}
  - {text: "avoid nothing", active: [mug], enable: [], disable: [], tags: [edge]}
  - {text: "cancel that", active: [mug], enable: [], disable: [mug], tags: [en, dialogue]}
  - {text: "evita el plátano y la taza azul", enable: [banana, mug], disable: [], tags: [es, compound]}
  - {text: "avoid the ketchup box", enable: [ketchup box], disable: [], tags: [en, new]}
  - {text: "leave the mug alone", active: [mug], enable: [], disable: [mug], tags: [en]}
  - {text: "take the banana away", active: [banana], enable: [], disable: [banana], tags: [en]}
  - {text: "grab the mug", enable: [], disable: [], tags: [edge]}
  - {text: "pick up the banana", enable: [], disable: [], tags: [edge]}
