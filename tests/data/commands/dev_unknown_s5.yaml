# DEVELOPMENT negatives for the semantic resolver, session 5 (issue 17): es/fr/it commands that
# name an object which is NOT among the known ones (the known objects are those of
# dev_multilingual_s5.yaml). The right answer keeps the phrase as spoken (it goes to grounding
# as free text); resolving it to a known object is wrong. Written with the out-of-vocabulary
# margin (semantic.OOV_MARGIN), whose dev positives are the foreign nouns of the other dev sets:
# without negatives a calibration would pick the smallest margin. Every noun of the list the
# session tried is here (bucket, hammer, notebook, keyboard, apple, towel, candle, sponge,
# scissors, remote, in the three languages), none left out by its score.
objects:
  - {name: stapler, description: black office stapler}
  - {name: teapot, description: white porcelain teapot}
  - {name: screwdriver, description: red screwdriver}
  - {name: tennis ball, description: yellow tennis ball}
  - {name: lemon, description: fresh lemon}
  - {name: wine glass, description: glass for wine}
  - {name: cutting board, description: wooden cutting board}
  - {name: laptop, description: silver laptop computer}
cases:
  - {text: "evita el cubo", enable: [cubo], disable: [], tags: [es, unknown]}
  - {text: "évite le seau", enable: [seau], disable: [], tags: [fr, unknown]}
  - {text: "evita il secchio", enable: [secchio], disable: [], tags: [it, unknown]}
  - {text: "evita el martillo", enable: [martillo], disable: [], tags: [es, unknown]}
  - {text: "évite le marteau", enable: [marteau], disable: [], tags: [fr, unknown]}
  - {text: "evita il martello", enable: [martello], disable: [], tags: [it, unknown]}
  - {text: "evita el cuaderno", enable: [cuaderno], disable: [], tags: [es, unknown]}
  - {text: "évite le cahier", enable: [cahier], disable: [], tags: [fr, unknown]}
  - {text: "evita il quaderno", enable: [quaderno], disable: [], tags: [it, unknown]}
  - {text: "evita el teclado", enable: [teclado], disable: [], tags: [es, unknown]}
  - {text: "évite le clavier", enable: [clavier], disable: [], tags: [fr, unknown]}
  - {text: "evita la tastiera", enable: [tastiera], disable: [], tags: [it, unknown]}
  - {text: "evita la manzana", enable: [manzana], disable: [], tags: [es, unknown]}
  - {text: "évite la pomme", enable: [pomme], disable: [], tags: [fr, unknown]}
  - {text: "evita la mela", enable: [mela], disable: [], tags: [it, unknown]}
  - {text: "evita la toalla", enable: [toalla], disable: [], tags: [es, unknown]}
  - {text: "évite la serviette", enable: [serviette], disable: [], tags: [fr, unknown]}
  - {text: "evita l'asciugamano", enable: [asciugamano], disable: [], tags: [it, unknown]}
  - {text: "evita la vela", enable: [vela], disable: [], tags: [es, unknown]}
  - {text: "évite la bougie", enable: [bougie], disable: [], tags: [fr, unknown]}
  - {text: "evita la candela", enable: [candela], disable: [], tags: [it, unknown]}
  - {text: "evita la esponja", enable: [esponja], disable: [], tags: [es, unknown]}
  - {text: "évite l'éponge", enable: [éponge], disable: [], tags: [fr, unknown]}
  - {text: "evita la spugna", enable: [spugna], disable: [], tags: [it, unknown]}
  - {text: "evita las tijeras", enable: [tijeras], disable: [], tags: [es, unknown]}
  - {text: "évite les ciseaux", enable: [ciseaux], disable: [], tags: [fr, unknown]}
  - {text: "evita le forbici", enable: [forbici], disable: [], tags: [it, unknown]}
  - {text: "evita el mando", enable: [mando], disable: [], tags: [es, unknown]}
  - {text: "évite la télécommande", enable: [télécommande], disable: [], tags: [fr, unknown]}
  - {text: "evita il telecomando", enable: [telecomando], disable: [], tags: [it, unknown]}
