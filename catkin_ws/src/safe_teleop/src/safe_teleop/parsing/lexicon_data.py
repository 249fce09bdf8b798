"""Word knowledge of the embedded parser: verbs in en/es/fr/it/ar, negation, exclusion,
quantifiers, pronouns, function words, a glossary of object words into English, synonyms and
categories. Entries are written naturally (accents, hamza); text.fold() is applied on load.
"""

from typing import Dict, List

ENABLE, DISABLE, STOP = "enable", "disable", "stop"

#: Verb phrases by intent and language. STOP alone ("stop") clears everything; STOP followed by
#: an ENABLE verb ("stop avoiding", "deja de evitar") is DISABLE.
VERBS: Dict[str, Dict[str, List[str]]] = {
    ENABLE: {
        "en": ["avoid", "avoiding", "avoids", "a void", "add", "include", "watch out for",
               "look out for", "be careful with", "careful with", "careful of", "mind",
               "keep away from", "stay away from", "keep clear of", "steer clear of", "dodge",
               "track", "start avoiding", "also avoid", "don't touch", "do not touch", "watch",
               "watch out", "look out", "careful around", "be careful around", "go around",
               "stay clear of", "keep off", "don't hit", "do not hit", "don't bump into"],
        "es": ["evita", "evitar", "evite", "evites", "evitad", "esquiva", "esquivar", "añade",
               "añadir", "agrega", "agregar", "incluye", "ten cuidado con", "cuidado con",
               "aléjate de", "no toques"],
        "fr": ["évite", "éviter", "évitez", "évites", "ajoute", "ajouter", "ajoutez", "inclus",
               "fais attention à", "faites attention à", "attention à", "contourne",
               "contourner", "ne touche pas", "esquive", "esquiver", "esquivez"],
        "it": ["evita", "evitare", "evitate", "schiva", "schivare", "aggira", "aggirare",
               "aggiungi", "aggiungere", "includi",
               "fai attenzione a", "attenzione a", "stai lontano da", "non toccare"],
        "ar": ["تجنب", "تجنبي", "تتجنب", "تفادى", "تفاد", "أضف", "اضف", "أضيفي", "احذر من",
               "انتبه إلى", "انتبه ل", "ابتعد عن", "لا تلمس"],
    },
    DISABLE: {
        "en": ["remove", "removes", "delete", "forget", "forget about", "ignore", "drop",
               "clear", "release", "discard", "take away", "take off", "unavoid",
               "no need to avoid", "you can touch", "cancel", "disable", "get rid of"],
        "es": ["quita", "quitar", "quite", "elimina", "eliminar", "borra", "borrar", "olvida",
               "olvidar", "olvídate de", "ignora", "ignorar", "saca", "sacar", "descarta",
               "cancela"],
        "fr": ["enlève", "enlever", "enlevez", "retire", "retirer", "retirez", "supprime",
               "supprimer", "supprimez", "oublie", "oublier", "oubliez", "ignore", "ignorer",
               "ignorez", "annule"],
        "it": ["rimuovi", "rimuovere", "rimuovete", "togli", "togliere", "elimina",
               "eliminare", "cancella", "dimentica", "dimenticare", "ignora", "ignorare",
               "scarta"],
        "ar": ["أزل", "ازل", "أزيلي", "ازيل", "احذف", "امسح", "انس", "انسى", "تجاهل", "اترك",
               "ألغ", "الغ"],
    },
    STOP: {
        "en": ["stop", "quit", "no more", "cease", "halt"],
        "es": ["para", "para de", "deja de", "dejar de", "detente", "basta", "alto"],
        "fr": ["arrête", "arrête de", "arrête d", "arrêtez", "arrêtez de", "arrêtez d",
               "cesse de", "stop"],
        "it": ["smetti", "smetti di", "smettila di", "basta", "ferma", "fermati", "stop"],
        "ar": ["توقف", "توقف عن", "قف", "كفى"],
    },
}

#: A closing preposition of a verb phrase fused with the article that follows (es/fr/it), so
#: "attention à" also reads "attention au ...", "avvicinarti a" "avvicinarti alla ...".
CONTRACTIONS: Dict[str, Dict[str, List[str]]] = {
    "es": {"a": ["al"], "de": ["del"]},
    "fr": {"à": ["au", "aux"], "de": ["du", "des"]},
    "it": {"a": ["al", "allo", "alla", "ai", "agli", "alle", "all"],
           "da": ["dal", "dallo", "dalla", "dai", "dagli", "dalle", "dall"],
           "di": ["del", "dello", "della", "dei", "degli", "delle", "dell"],
           "con": ["col"], "su": ["sul", "sullo", "sulla", "sui", "sugli", "sulle", "sull"]},
}

#: Negation before a verb ("don't avoid", "ne ... pas", "non evitare", "لا تتجنب").
NEGATION_BEFORE = ["not", "never", "no", "no longer", "non", "ne", "n", "ya no", "لا", "لن"]
#: Particles right after a verb that complete a negation ("n'évite pas", "non evitare più").
NEGATION_AFTER = ["pas", "jamais", "plus", "più", "más", "anymore", "any more"]
#: Of those, the ones that negate on their own ("évite pas la moutarde").
NEGATION_AFTER_ALONE = ["pas", "jamais"]
#: Inside an object list: what follows is excluded ("everything except the mustard").
EXCLUSION = ["except", "except for", "but not", "not", "apart from", "other than",
             "excluding", "but", "excepto", "menos", "salvo", "sin",
             "pero no", "no", "sauf", "excepté", "hormis", "à part", "mais pas", "pas",
             "tranne", "eccetto", "fuorché", "ma non", "non", "ما عدا", "ماعدا", "عدا",
             "إلا", "سوى", "باستثناء", "لكن ليس", "ليس", "لا"]
#: "but" alone is an exclusion only when a negation follows; these are plain separators.
SEPARATORS = ["and", "also", "too", "as well", "as well as", "plus", "then", "and then",
              "after that", "y", "e", "et", "ed", "también", "tambien", "luego", "después",
              "aussi", "puis", "ensuite", "anche", "poi", "inoltre", "و", "ثم", "أيضا", "ايضا",
              "pero", "mais", "ma", "لكن", "now", "please", "por favor", "s il te plait",
              "s il vous plait", "per favore", "من فضلك", "okay", "ok"]
#: Everything / all / both (the object list means all known objects, or all of a category).
QUANTIFIERS = ["all", "everything", "every", "each", "both", "all of", "todo", "todos", "todas",
               "ambos", "ambas", "los dos", "las dos", "tout", "tous", "toutes", "les deux",
               "tutto", "tutti", "tutte", "entrambi", "entrambe", "tutti e due", "كل", "الكل",
               "جميع", "كلها", "كلاهما", "كليهما"]
#: Back-references resolved by the dialogue state ("remove it").
PRONOUNS = ["it", "them", "that", "this", "those", "these", "that one", "this one", "lo",
            "la", "los", "las", "eso", "esto", "le", "les", "ça", "cela", "ceci", "li", "quello",
            "quella", "questo", "questa", "quelli", "ه", "ها", "هم", "هذا", "هذه", "ذلك",
            "تلك"]
#: Function words dropped from object phrases.
FUNCTION_WORDS = ["the", "a", "an", "of", "to", "with", "from", "for", "please", "my", "your",
                  "our", "some", "any", "on", "in", "at", "up", "now", "again", "just", "also",
                  "is", "are", "you", "can", "could", "would", "should", "i", "we", "want",
                  "need", "do", "does", "go", "ahead", "there", "here", "right", "left",
                  "el", "la", "los", "las", "un", "una", "unos", "unas", "de", "del", "al", "con",
                  "lo", "le", "les", "une", "des", "du", "l", "d", "à", "au", "aux", "avec",
                  "il", "lo", "gli", "uno", "di", "del", "della", "dei", "degli", "delle", "al",
                  "alla", "col", "con", "da", "dal", "dalla", "ال", "من", "عن", "على", "إلى",
                  "في", "مع", "ل", "ب", "ya", "favor", "por", "please", "ok", "okay", "hey",
                  "robot", "tiago", "uh", "um", "er", "erm", "ah", "eh", "hmm", "mmm", "euh",
                  "bueno", "pues", "allora", "ehm", "now", "ahora", "maintenant", "ora", "الآن",
                  "الان",
                  # time adverbs that close a command in any of the languages ("puoi toccare
                  # il quaderno adesso", "ya puedes tocarlo ya")
                  "adesso", "ormai", "subito", "désormais", "enseguida", "already",
                  "anymore", "today", "hoy", "aujourd hui", "oggi"]
#: Generic nouns that carry no identity ("the yellow thing" is "the yellow ...").
GENERIC = ["thing", "things", "object", "objects", "item", "items", "stuff", "one", "ones",
           "obstacle", "obstacles", "of them", "cosa", "cosas", "objeto", "objetos", "chose",
           "choses", "objet", "objets", "truc", "trucs", "oggetto", "oggetti", "cose",
           "شيء", "أشياء", "اشياء", "الأشياء", "الاشياء", "جسم", "أجسام",
           # "avoid nothing" names nothing
           "nothing", "none", "nada", "ninguno", "rien", "aucun", "niente", "nessuno",
           "لا شيء"]
#: Verbs split around their object ("take the mustard off the list", "leave the mug alone"):
#: verb word -> particles that make it a disable verb when they follow within a few words.
SPLIT_VERBS = {"take": ["off", "away", "out"], "leave": ["alone", "be"],
               "put": ["away", "back"], "strike": ["off", "out"], "cross": ["off", "out"]}
#: Nouns for the obstacle list itself ("off the list").
LIST_WORDS = ["list", "set", "obstacle list", "obstacles list", "lista", "liste"]

#: Container words that may follow a name without changing what it names ("mustard jar").
CONTAINERS = ["jar", "pot", "tube", "bottle", "can", "tin", "pack", "package", "packet",
              "container", "box", "carton", "bag", "cup", "glass", "bowl"]

#: Foreign object words (and plural forms) glossed into English.
GLOSSARY: Dict[str, str] = {
    # colours
    "rojo": "red", "roja": "red", "rojos": "red", "rojas": "red", "rouge": "red",
    "rouges": "red", "rosso": "red", "rossa": "red", "rossi": "red", "rosse": "red",
    "أحمر": "red", "حمراء": "red",
    "amarillo": "yellow", "amarilla": "yellow", "amarillos": "yellow", "amarillas": "yellow",
    "jaune": "yellow", "jaunes": "yellow", "giallo": "yellow", "gialla": "yellow",
    "gialli": "yellow", "gialle": "yellow", "أصفر": "yellow", "صفراء": "yellow",
    "verde": "green", "verdes": "green", "vert": "green", "verte": "green", "verts": "green",
    "vertes": "green", "verdi": "green", "أخضر": "green", "خضراء": "green",
    "azul": "blue", "azules": "blue", "bleu": "blue", "bleue": "blue", "bleus": "blue",
    "bleues": "blue", "blu": "blue", "azzurro": "blue", "azzurra": "blue", "أزرق": "blue",
    "زرقاء": "blue",
    "gris": "gray", "grise": "gray", "grises": "gray", "grigio": "gray", "grigia": "gray",
    "grigi": "gray", "grigie": "gray", "رمادي": "gray", "رمادية": "gray", "grey": "gray",
    "negro": "black", "negra": "black", "noir": "black", "noire": "black", "nero": "black",
    "nera": "black", "أسود": "black", "سوداء": "black",
    "blanco": "white", "blanca": "white", "blanc": "white", "blanche": "white",
    "bianco": "white", "bianca": "white", "أبيض": "white", "بيضاء": "white",
    "naranja": "orange", "arancione": "orange", "برتقالي": "orange",
    "marrón": "brown", "marron": "brown", "marrone": "brown", "بني": "brown",
    "rosa": "pink", "rose": "pink", "وردي": "pink", "morado": "purple", "violet": "purple",
    "viola": "purple", "بنفسجي": "purple",
    # nouns
    "caja": "box", "cajas": "boxes", "boîte": "box", "boîtes": "boxes", "boite": "box",
    "carton": "box", "scatola": "box", "scatole": "boxes", "صندوق": "box", "صناديق": "boxes",
    "علبة": "box", "علب": "boxes",
    "botella": "bottle", "botellas": "bottles", "bouteille": "bottle",
    "bouteilles": "bottles", "flacon": "bottle", "bottiglia": "bottle", "bottiglie": "bottles",
    "زجاجة": "bottle", "زجاجات": "bottles", "قارورة": "bottle",
    "salsa": "sauce", "salsas": "sauces", "salse": "sauces", "صلصة": "sauce",
    "صلصات": "sauces", "صوص": "sauce", "condimento": "condiment", "condimentos": "condiments",
    "condiment": "condiment", "condiments": "condiments", "condimenti": "condiments",
    "kétchup": "ketchup", "catsup": "ketchup", "كاتشب": "ketchup", "كاتشاب": "ketchup",
    "كتشب": "ketchup", "mostaza": "mustard", "moutarde": "mustard", "senape": "mustard",
    "mostarda": "mustard", "خردل": "mustard", "مسطردة": "mustard", "مستردة": "mustard",
    "mayonesa": "mayonnaise", "maionese": "mayonnaise", "مايونيز": "mayonnaise",
    "taza": "mug", "tazza": "mug", "tasse": "mug", "كوب": "mug", "فنجان": "mug",
    "vaso": "glass", "verre": "glass", "bicchiere": "glass", "كأس": "glass",
    "lata": "can", "canette": "can", "lattina": "can", "herramienta": "tool",
    "herramientas": "tools", "outil": "tool", "outils": "tools", "attrezzo": "tool",
    "attrezzi": "tools", "strumento": "tool", "أداة": "tool", "أدوات": "tools",
    "taladro": "drill", "perceuse": "drill", "trapano": "drill", "مثقاب": "drill",
    "martillo": "hammer", "marteau": "hammer", "martello": "hammer", "مطرقة": "hammer",
    "manzana": "apple", "pomme": "apple", "mela": "apple", "تفاحة": "apple",
    "plátano": "banana", "banane": "banana", "موزة": "banana", "موز": "banana",
    "mesa": "table", "tavolo": "table", "طاولة": "table", "silla": "chair",
    "chaise": "chair", "sedia": "chair", "كرسي": "chair", "pelota": "ball", "balle": "ball",
    "ballon": "ball", "palla": "ball", "كرة": "ball", "libro": "book", "livre": "book",
    "كتاب": "book", "plato": "plate", "assiette": "plate", "piatto": "plate", "صحن": "plate",
    "tazón": "bowl", "bol": "bowl", "ciotola": "bowl", "وعاء": "bowl",
    "grande": "big", "grand": "big", "كبير": "big", "pequeño": "small", "pequeña": "small",
    "petit": "small", "petite": "small", "piccolo": "small", "piccola": "small",
    "صغير": "small",
}

#: English synonyms of object concepts: phrase -> concept word (matched against names too).
SYNONYMS: Dict[str, str] = {
    "red sauce": "ketchup", "tomato sauce": "ketchup", "tomato ketchup": "ketchup",
    "catsup": "ketchup", "yellow sauce": "mustard", "dijon": "mustard",
    "mayo": "mayonnaise", "white sauce": "mayonnaise", "cup": "mug", "crate": "box",
    "carton": "box", "package": "box", "parcel": "box", "tin": "can", "soda": "can",
    "flask": "bottle", "tumbler": "glass",
}

#: Categories: a word that names a kind -> the concept words of its members.
CATEGORIES: Dict[str, List[str]] = {
    "sauce": ["ketchup", "mustard", "mayonnaise", "sauce", "bbq", "sriracha"],
    "condiment": ["ketchup", "mustard", "mayonnaise", "sauce", "salt", "pepper"],
    "bottle": ["ketchup", "mustard", "mayonnaise", "bottle", "water"],
    "box": ["box", "crate", "carton", "package", "parcel"],
    "tool": ["tool", "drill", "hammer", "screwdriver", "wrench", "pliers", "saw", "scissors"],
    "fruit": ["fruit", "apple", "banana", "orange", "lemon", "pear"],
    "container": ["box", "mug", "can", "bottle", "bowl", "jar", "glass"],
    "drink": ["can", "soda", "juice", "water", "coke", "bottle"],
    "cup": ["mug", "cup", "glass"],
}

#: Neutral modifiers: ignored when they match nothing ("the big red bottle" is the ketchup).
MODIFIERS = ["big", "small", "large", "little", "tall", "short", "round", "square", "plastic",
             "metal", "wooden", "empty", "full", "open", "closed", "new", "old", "other",
             "first", "second", "last", "same", "whole"]
#: Articles before which a verb-looking word is an adjective ("the clear bottle").
DETERMINERS = ["the", "a", "an", "this", "that", "el", "la", "los", "las", "un", "una", "le",
               "les", "une", "des", "il", "lo", "gli", "uno", "l"]

COLORS = ["red", "yellow", "green", "blue", "gray", "black", "white", "orange", "brown", "pink",
          "purple"]
