$offlisting
$offdigit

EQUATIONS
	c02_1_
	c02_2_
	c02_3_
	c03_x_0_0_
	c03_x_0_1_
	c04_y_0_0_
	c04_y_0_1_
	c05_heading_0_0_
	c05_heading_0_1_
	c08_face_1__hi
	c08_face_2__hi
	c08_face_3__hi
	c08_face_4__hi
	c08_face_5__hi
	c08_face_6__hi
	c08_face_7__hi
	c08_face_8__hi
	c08_face_9__hi
	c08_face_10__hi
	c08_face_11__hi
	c08_face_12__hi
	c08_face_13__hi
	c08_face_14__hi
	c08_face_15__hi
	c08_face_16__hi
	c08_face_17__hi
	c08_face_18__hi
	c08_face_19__hi
	c08_face_20__hi
	c08_face_21__hi
	c08_face_22__hi
	c08_face_23__hi
	c08_face_24__hi
	c08_face_25__hi
	c08_face_26__hi
	c08_face_27__hi
	c08_face_28__hi
	c08_face_29__hi
	c08_face_30__hi
	c08_face_31__hi
	c08_face_32__hi
	c08_face_33__hi
	c08_face_34__hi
	c08_face_35__hi
	c08_face_36__hi
	c08_face_37__hi
	c08_face_38__hi
	c08_face_39__hi
	c08_face_40__hi
	c08_face_41__hi
	c08_face_42__hi
	c08_face_43__hi
	c08_face_44__hi
	c08_face_45__hi
	c08_face_46__hi
	c08_face_47__hi
	c08_face_48__hi
	c08_face_49__hi
	c08_face_50__hi
	c08_face_51__hi
	c08_face_52__hi
	c08_face_53__hi
	c08_face_54__hi
	c08_face_55__hi
	c08_face_56__hi
	c08_face_57__hi
	c08_face_58__hi
	c08_face_59__hi
	c08_face_60__hi
	c08_face_61__hi
	c08_face_62__hi
	c08_face_63__hi
	c08_face_64__hi
	c08_face_65__hi
	c08_face_66__hi
	c08_face_67__hi
	c08_face_68__hi
	c08_face_69__hi
	c08_face_70__hi
	c08_face_71__hi
	c08_face_72__hi
	c08_face_73__hi
	c08_face_74__hi
	c08_face_75__hi
	c08_face_76__hi
	c08_face_77__hi
	c08_face_78__hi
	c08_face_79__hi
	c08_face_80__hi
	c09_outside_1__hi
	c09_outside_2__hi
	c09_outside_3__hi
	c09_outside_4__hi
	c09_outside_5__hi
	c09_outside_6__hi
	c09_outside_7__hi
	c09_outside_8__hi
	c09_outside_9__hi
	c09_outside_10__hi
	c09_outside_11__hi
	c09_outside_12__hi
	c09_outside_13__hi
	c09_outside_14__hi
	c09_outside_15__hi
	c09_outside_16__hi
	c15_1__hi
	c15_2__hi
	c15_3__hi
	c15_4__hi
	c15_5__hi
	c15_6__hi
	c15_7__hi
	c15_8__hi
	c15_9__hi
	c15_10__hi
	c15_11__hi
	c15_12__hi
	c15_13__hi
	c15_14__hi
	c15_15__hi
	c15_16__hi
	c15_17__hi
	c15_18__hi
	c15_19__hi
	c15_20__hi
	c15_21__hi
	c15_22__hi
	c15_23__hi
	c15_24__hi
	c15_25__hi
	c15_26__hi
	c15_27__hi
	c15_28__hi
	c15_29__hi
	c15_30__hi
	c15_31__hi
	c15_32__hi
	c15_33__hi
	c15_34__hi
	c15_35__hi
	c15_36__hi
	c15_37__hi
	c15_38__hi
	c15_39__hi
	c15_40__hi
	c15_41__hi
	c15_42__hi
	c15_43__hi
	c15_44__hi
	c15_45__hi
	c15_46__hi
	c15_47__hi
	c15_48__hi
	c15_49__hi
	c15_50__hi
	c15_51__hi
	c15_52__hi
	c15_53__hi
	c15_54__hi
	c15_55__hi
	c15_56__hi
	c15_57__hi
	c15_58__hi
	c15_59__hi
	c15_60__hi
	c15_61__hi
	c15_62__hi
	c15_63__hi
	c15_64__hi
	c15_65__hi
	c15_66__hi
	c15_67__hi
	c15_68__hi
	c15_69__hi
	c15_70__hi
	c15_71__hi
	c15_72__hi
	c15_73__hi
	c15_74__hi
	c15_75__hi
	c15_76__hi
	c15_77__hi
	c15_78__hi
	c15_79__hi
	c15_80__hi
	c15_81__hi
	c15_82__hi
	c15_83__hi
	c15_84__hi
	c15_85__hi
	c15_86__hi
	c15_87__hi
	c15_88__hi
	c15_89__hi
	c15_90__hi
	c15_91__hi
	c15_92__hi
	c15_93__hi
	c15_94__hi
	c15_95__hi
	c15_96__hi
	c15_97__hi
	c15_98__hi
	c15_99__hi
	c15_100__hi
	c15_101__hi
	c15_102__hi
	c15_103__hi
	c15_104__hi
	c15_105__hi
	c15_106__hi
	c15_107__hi
	c15_108__hi
	c15_109__hi
	c15_110__hi
	c15_111__hi
	c15_112__hi
	c15_113__hi
	c15_114__hi
	c15_115__hi
	c15_116__hi
	c15_117__hi
	c15_118__hi
	c15_119__hi
	c15_120__hi
	c15_121__hi
	c15_122__hi
	c15_123__hi
	c15_124__hi
	c15_125__hi
	c15_126__hi
	c15_127__hi
	c15_128__hi
	c15_129__hi
	c15_130__hi
	c15_131__hi
	c15_132__hi
	c15_133__hi
	c15_134__hi
	c15_135__hi
	c15_136__hi
	c15_137__hi
	c15_138__hi
	c15_139__hi
	c15_140__hi
	c15_141__hi
	c15_142__hi
	c15_143__hi
	c15_144__hi
	c15_145__hi
	c15_146__hi
	c15_147__hi
	c15_148__hi
	c15_149__hi
	c15_150__hi
	c15_151__hi
	c15_152__hi
	c15_153__hi
	c15_154__hi
	c15_155__hi
	c15_156__hi
	c15_157__hi
	c15_158__hi
	c15_159__hi
	c15_160__hi
	c15_161__hi
	c15_162__hi
	c15_163__hi
	c15_164__hi
	c15_165__hi
	c15_166__hi
	c15_167__hi
	c15_168__hi
	c15_169__hi
	c15_170__hi
	c15_171__hi
	c15_172__hi
	c15_173__hi
	c15_174__hi
	c15_175__hi
	c15_176__hi
	c15_177__hi
	c15_178__hi
	c15_179__hi
	c15_180__hi
	c15_181__hi
	c15_182__hi
	c15_183__hi
	c15_184__hi
	c15_185__hi
	c15_186__hi
	c15_187__hi
	c15_188__hi
	c15_189__hi
	c15_190__hi
	c15_191__hi
	c15_192__hi
	c15_193__hi
	c15_194__hi
	c15_195__hi
	c15_196__hi
	c15_197__hi
	c15_198__hi
	c15_199__hi
	c15_200__hi
	c15_201__hi
	c15_202__hi
	c15_203__hi
	c15_204__hi
	c15_205__hi
	c15_206__hi
	c15_207__hi
	c15_208__hi
	c15_209__hi
	c15_210__hi
	c15_211__hi
	c15_212__hi
	c15_213__hi
	c15_214__hi
	c15_215__hi
	c15_216__hi
	c15_217__hi
	c15_218__hi
	c15_219__hi
	c15_220__hi
	c15_221__hi
	c15_222__hi
	c15_223__hi
	c15_224__hi
	c15_225__hi
	c15_226__hi
	c15_227__hi
	c15_228__hi
	c15_229__hi
	c15_230__hi
	c15_231__hi
	c15_232__hi
	c15_233__hi
	c15_234__hi
	c15_235__hi
	c15_236__hi
	c15_237__hi
	c15_238__hi
	c15_239__hi
	c15_240__hi
	c15_241__hi
	c15_242__hi
	c15_243__hi
	c15_244__hi
	c15_245__hi
	c15_246__hi
	c15_247__hi
	c15_248__hi
	c15_249__hi
	c15_250__hi
	c15_251__hi
	c15_252__hi
	c15_253__hi
	c15_254__hi
	c15_255__hi
	c15_256__hi
	c15_257__hi
	c15_258__hi
	c15_259__hi
	c15_260__hi
	c15_261__hi
	c15_262__hi
	c15_263__hi
	c15_264__hi
	c15_265__hi
	c15_266__hi
	c15_267__hi
	c15_268__hi
	c15_269__hi
	c15_270__hi
	c15_271__hi
	c15_272__hi
	c15_273__hi
	c15_274__hi
	c15_275__hi
	c15_276__hi
	c15_277__hi
	c15_278__hi
	c15_279__hi
	c15_280__hi
	c15_281__hi
	c15_282__hi
	c15_283__hi
	c15_284__hi
	c15_285__hi
	c15_286__hi
	c15_287__hi
	c15_288__hi
	c15_289__hi
	c15_290__hi
	c15_291__hi
	c15_292__hi
	c15_293__hi
	c15_294__hi
	c15_295__hi
	c15_296__hi
	c15_297__hi
	c15_298__hi
	c15_299__hi
	c15_300__hi
	c15_301__hi
	c15_302__hi
	c15_303__hi
	c15_304__hi
	c15_305__hi
	c15_306__hi
	c15_307__hi
	c15_308__hi
	c15_309__hi
	c15_310__hi
	c15_311__hi
	c15_312__hi
	c15_313__hi
	c15_314__hi
	c15_315__hi
	c15_316__hi
	c15_317__hi
	c15_318__hi
	c15_319__hi
	c15_320__hi
	c15_321__hi
	c15_322__hi
	c15_323__hi
	c15_324__hi
	c15_325__hi
	c15_326__hi
	c15_327__hi
	c15_328__hi
	c15_329__hi
	c15_330__hi
	c15_331__hi
	c15_332__hi
	c15_333__hi
	c15_334__hi
	c15_335__hi
	c15_336__hi
	c15_337__hi
	c15_338__hi
	c15_339__hi
	c15_340__hi
	c15_341__hi
	c15_342__hi
	c15_343__hi
	c15_344__hi
	c15_345__hi
	c15_346__hi
	c15_347__hi
	c15_348__hi
	c15_349__hi
	c15_350__hi
	c15_351__hi
	c15_352__hi
	c15_353__hi
	c15_354__hi
	c15_355__hi
	c15_356__hi
	c15_357__hi
	c15_358__hi
	c15_359__hi
	c15_360__hi
	c15_361__hi
	c15_362__hi
	c15_363__hi
	c15_364__hi
	c15_365__hi
	c15_366__hi
	c15_367__hi
	c15_368__hi
	c15_369__hi
	c15_370__hi
	c15_371__hi
	c15_372__hi
	c15_373__hi
	c15_374__hi
	c15_375__hi
	c15_376__hi
	c15_377__hi
	c15_378__hi
	c15_379__hi
	c15_380__hi
	c15_381__hi
	c15_382__hi
	c15_383__hi
	c15_384__hi
	c15_385__hi
	c15_386__hi
	c15_387__hi
	c15_388__hi
	c15_389__hi
	c15_390__hi
	c15_391__hi
	c15_392__hi
	c15_393__hi
	c15_394__hi
	c15_395__hi
	c15_396__hi
	c15_397__hi
	c15_398__hi
	c15_399__hi
	c15_400__hi
	c15_401__hi
	c15_402__hi
	c15_403__hi
	c15_404__hi
	c15_405__hi
	c15_406__hi
	c15_407__hi
	c15_408__hi
	c15_409__hi
	c15_410__hi
	c15_411__hi
	c15_412__hi
	c15_413__hi
	c15_414__hi
	c15_415__hi
	c15_416__hi
	c15_417__hi
	c15_418__hi
	c15_419__hi
	c15_420__hi
	c15_421__hi
	c15_422__hi
	c15_423__hi
	c15_424__hi
	c15_425__hi
	c15_426__hi
	c15_427__hi
	c15_428__hi
	c15_429__hi
	c15_430__hi
	c15_431__hi
	c15_432__hi
	c15_433__hi
	c15_434__hi
	c15_435__hi
	c15_436__hi
	c15_437__hi
	c15_438__hi
	c15_439__hi
	c15_440__hi
	c15_441__hi
	c15_442__hi
	c15_443__hi
	c15_444__hi
	c15_445__hi
	c15_446__hi
	c15_447__hi
	c15_448__hi
	c15_449__hi
	c15_450__hi
	c15_451__hi
	c15_452__hi
	c15_453__hi
	c15_454__hi
	c15_455__hi
	c15_456__hi
	c15_457__hi
	c15_458__hi
	c15_459__hi
	c15_460__hi
	c15_461__hi
	c15_462__hi
	c15_463__hi
	c15_464__hi
	c15_465__hi
	c15_466__hi
	c15_467__hi
	c15_468__hi
	c15_469__hi
	c15_470__hi
	c15_471__hi
	c15_472__hi
	c15_473__hi
	c15_474__hi
	c15_475__hi
	c15_476__hi
	c15_477__hi
	c15_478__hi
	c15_479__hi
	c15_480__hi
	c15_481__hi
	c15_482__hi
	c15_483__hi
	c15_484__hi
	c15_485__hi
	c15_486__hi
	c15_487__hi
	c15_488__hi
	c15_489__hi
	c15_490__hi
	c15_491__hi
	c15_492__hi
	c15_493__hi
	c15_494__hi
	c15_495__hi
	c15_496__hi
	c15_497__hi
	c15_498__hi
	c15_499__hi
	c15_500__hi
	c15_501__hi
	c15_502__hi
	c15_503__hi
	c15_504__hi
	c15_505__hi
	c15_506__hi
	c15_507__hi
	c15_508__hi
	c15_509__hi
	c15_510__hi
	c15_511__hi
	c15_512__hi
	c15_513__hi
	c15_514__hi
	c15_515__hi
	c15_516__hi
	c15_517__hi
	c15_518__hi
	c15_519__hi
	c15_520__hi
	c15_521__hi
	c15_522__hi
	c15_523__hi
	c15_524__hi
	c15_525__hi
	c15_526__hi
	c15_527__hi
	c15_528__hi
	c15_529__hi
	c15_530__hi
	c15_531__hi
	c15_532__hi
	c15_533__hi
	c15_534__hi
	c15_535__hi
	c15_536__hi
	c15_537__hi
	c15_538__hi
	c15_539__hi
	c15_540__hi
	c15_541__hi
	c15_542__hi
	c15_543__hi
	c15_544__hi
	c15_545__hi
	c15_546__hi
	c15_547__hi
	c15_548__hi
	c15_549__hi
	c15_550__hi
	c15_551__hi
	c15_552__hi
	c15_553__hi
	c15_554__hi
	c15_555__hi
	c15_556__hi
	c15_557__hi
	c15_558__hi
	c15_559__hi
	c15_560__hi
	c15_561__hi
	c15_562__hi
	c15_563__hi
	c15_564__hi
	c15_565__hi
	c15_566__hi
	c15_567__hi
	c15_568__hi
	c15_569__hi
	c15_570__hi
	c15_571__hi
	c15_572__hi
	c15_573__hi
	c15_574__hi
	c15_575__hi
	c15_576__hi
	c16_1__hi
	c16_2__hi
	c16_3__hi
	c16_4__hi
	c16_5__hi
	c16_6__hi
	c16_7__hi
	c16_8__hi
	c16_9__hi
	c16_10__hi
	c16_11__hi
	c16_12__hi
	c16_13__hi
	c16_14__hi
	c16_15__hi
	c16_16__hi
	c16_17__hi
	c16_18__hi
	c16_19__hi
	c16_20__hi
	c16_21__hi
	c16_22__hi
	c16_23__hi
	c16_24__hi
	c16_25__hi
	c16_26__hi
	c16_27__hi
	c16_28__hi
	c16_29__hi
	c16_30__hi
	c16_31__hi
	c16_32__hi
	c16_33__hi
	c16_34__hi
	c16_35__hi
	c16_36__hi
	c16_37__hi
	c16_38__hi
	c16_39__hi
	c16_40__hi
	c16_41__hi
	c16_42__hi
	c16_43__hi
	c16_44__hi
	c16_45__hi
	c16_46__hi
	c16_47__hi
	c16_48__hi
	c16_49__hi
	c16_50__hi
	c16_51__hi
	c16_52__hi
	c16_53__hi
	c16_54__hi
	c16_55__hi
	c16_56__hi
	c16_57__hi
	c16_58__hi
	c16_59__hi
	c16_60__hi
	c16_61__hi
	c16_62__hi
	c16_63__hi
	c16_64__hi
	c16_65__hi
	c16_66__hi
	c16_67__hi
	c16_68__hi
	c16_69__hi
	c16_70__hi
	c16_71__hi
	c16_72__hi
	c16_73__hi
	c16_74__hi
	c16_75__hi
	c16_76__hi
	c16_77__hi
	c16_78__hi
	c16_79__hi
	c16_80__hi
	c16_81__hi
	c16_82__hi
	c16_83__hi
	c16_84__hi
	c16_85__hi
	c16_86__hi
	c16_87__hi
	c16_88__hi
	c16_89__hi
	c16_90__hi
	c16_91__hi
	c16_92__hi
	c16_93__hi
	c16_94__hi
	c16_95__hi
	c16_96__hi
	c16_97__hi
	c16_98__hi
	c16_99__hi
	c16_100__hi
	c16_101__hi
	c16_102__hi
	c16_103__hi
	c16_104__hi
	c16_105__hi
	c16_106__hi
	c16_107__hi
	c16_108__hi
	c16_109__hi
	c16_110__hi
	c16_111__hi
	c16_112__hi
	c16_113__hi
	c16_114__hi
	c16_115__hi
	c16_116__hi
	c16_117__hi
	c16_118__hi
	c16_119__hi
	c16_120__hi
	c16_121__hi
	c16_122__hi
	c16_123__hi
	c16_124__hi
	c16_125__hi
	c16_126__hi
	c16_127__hi
	c16_128__hi
	c16_129__hi
	c16_130__hi
	c16_131__hi
	c16_132__hi
	c16_133__hi
	c16_134__hi
	c16_135__hi
	c16_136__hi
	c16_137__hi
	c16_138__hi
	c16_139__hi
	c16_140__hi
	c16_141__hi
	c16_142__hi
	c16_143__hi
	c16_144__hi
	c16_145__hi
	c16_146__hi
	c16_147__hi
	c16_148__hi
	c16_149__hi
	c16_150__hi
	c16_151__hi
	c16_152__hi
	c16_153__hi
	c16_154__hi
	c16_155__hi
	c16_156__hi
	c16_157__hi
	c16_158__hi
	c16_159__hi
	c16_160__hi
	c16_161__hi
	c16_162__hi
	c16_163__hi
	c16_164__hi
	c16_165__hi
	c16_166__hi
	c16_167__hi
	c16_168__hi
	c16_169__hi
	c16_170__hi
	c16_171__hi
	c16_172__hi
	c16_173__hi
	c16_174__hi
	c16_175__hi
	c16_176__hi
	c16_177__hi
	c16_178__hi
	c16_179__hi
	c16_180__hi
	c16_181__hi
	c16_182__hi
	c16_183__hi
	c16_184__hi
	c16_185__hi
	c16_186__hi
	c16_187__hi
	c16_188__hi
	c16_189__hi
	c16_190__hi
	c16_191__hi
	c16_192__hi
	c16_193__hi
	c16_194__hi
	c16_195__hi
	c16_196__hi
	c16_197__hi
	c16_198__hi
	c16_199__hi
	c16_200__hi
	c16_201__hi
	c16_202__hi
	c16_203__hi
	c16_204__hi
	c16_205__hi
	c16_206__hi
	c16_207__hi
	c16_208__hi
	c16_209__hi
	c16_210__hi
	c16_211__hi
	c16_212__hi
	c16_213__hi
	c16_214__hi
	c16_215__hi
	c16_216__hi
	c16_217__hi
	c16_218__hi
	c16_219__hi
	c16_220__hi
	c16_221__hi
	c16_222__hi
	c16_223__hi
	c16_224__hi
	c16_225__hi
	c16_226__hi
	c16_227__hi
	c16_228__hi
	c16_229__hi
	c16_230__hi
	c16_231__hi
	c16_232__hi
	c16_233__hi
	c16_234__hi
	c16_235__hi
	c16_236__hi
	c16_237__hi
	c16_238__hi
	c16_239__hi
	c16_240__hi
	c16_241__hi
	c16_242__hi
	c16_243__hi
	c16_244__hi
	c16_245__hi
	c16_246__hi
	c16_247__hi
	c16_248__hi
	c16_249__hi
	c16_250__hi
	c16_251__hi
	c16_252__hi
	c16_253__hi
	c16_254__hi
	c16_255__hi
	c16_256__hi
	c16_257__hi
	c16_258__hi
	c16_259__hi
	c16_260__hi
	c16_261__hi
	c16_262__hi
	c16_263__hi
	c16_264__hi
	c16_265__hi
	c16_266__hi
	c16_267__hi
	c16_268__hi
	c16_269__hi
	c16_270__hi
	c16_271__hi
	c16_272__hi
	c16_273__hi
	c16_274__hi
	c16_275__hi
	c16_276__hi
	c16_277__hi
	c16_278__hi
	c16_279__hi
	c16_280__hi
	c16_281__hi
	c16_282__hi
	c16_283__hi
	c16_284__hi
	c16_285__hi
	c16_286__hi
	c16_287__hi
	c16_288__hi
	c16_289__hi
	c16_290__hi
	c16_291__hi
	c16_292__hi
	c16_293__hi
	c16_294__hi
	c16_295__hi
	c16_296__hi
	c16_297__hi
	c16_298__hi
	c16_299__hi
	c16_300__hi
	c16_301__hi
	c16_302__hi
	c16_303__hi
	c16_304__hi
	c16_305__hi
	c16_306__hi
	c16_307__hi
	c16_308__hi
	c16_309__hi
	c16_310__hi
	c16_311__hi
	c16_312__hi
	c16_313__hi
	c16_314__hi
	c16_315__hi
	c16_316__hi
	c16_317__hi
	c16_318__hi
	c16_319__hi
	c16_320__hi
	c16_321__hi
	c16_322__hi
	c16_323__hi
	c16_324__hi
	c16_325__hi
	c16_326__hi
	c16_327__hi
	c16_328__hi
	c16_329__hi
	c16_330__hi
	c16_331__hi
	c16_332__hi
	c16_333__hi
	c16_334__hi
	c16_335__hi
	c16_336__hi
	c16_337__hi
	c16_338__hi
	c16_339__hi
	c16_340__hi
	c16_341__hi
	c16_342__hi
	c16_343__hi
	c16_344__hi
	c16_345__hi
	c16_346__hi
	c16_347__hi
	c16_348__hi
	c16_349__hi
	c16_350__hi
	c16_351__hi
	c16_352__hi
	c16_353__hi
	c16_354__hi
	c16_355__hi
	c16_356__hi
	c16_357__hi
	c16_358__hi
	c16_359__hi
	c16_360__hi
	c16_361__hi
	c16_362__hi
	c16_363__hi
	c16_364__hi
	c16_365__hi
	c16_366__hi
	c16_367__hi
	c16_368__hi
	c16_369__hi
	c16_370__hi
	c16_371__hi
	c16_372__hi
	c16_373__hi
	c16_374__hi
	c16_375__hi
	c16_376__hi
	c16_377__hi
	c16_378__hi
	c16_379__hi
	c16_380__hi
	c16_381__hi
	c16_382__hi
	c16_383__hi
	c16_384__hi
	c16_385__hi
	c16_386__hi
	c16_387__hi
	c16_388__hi
	c16_389__hi
	c16_390__hi
	c16_391__hi
	c16_392__hi
	c16_393__hi
	c16_394__hi
	c16_395__hi
	c16_396__hi
	c16_397__hi
	c16_398__hi
	c16_399__hi
	c16_400__hi
	c16_401__hi
	c16_402__hi
	c16_403__hi
	c16_404__hi
	c16_405__hi
	c16_406__hi
	c16_407__hi
	c16_408__hi
	c16_409__hi
	c16_410__hi
	c16_411__hi
	c16_412__hi
	c16_413__hi
	c16_414__hi
	c16_415__hi
	c16_416__hi
	c16_417__hi
	c16_418__hi
	c16_419__hi
	c16_420__hi
	c16_421__hi
	c16_422__hi
	c16_423__hi
	c16_424__hi
	c16_425__hi
	c16_426__hi
	c16_427__hi
	c16_428__hi
	c16_429__hi
	c16_430__hi
	c16_431__hi
	c16_432__hi
	c16_433__hi
	c16_434__hi
	c16_435__hi
	c16_436__hi
	c16_437__hi
	c16_438__hi
	c16_439__hi
	c16_440__hi
	c16_441__hi
	c16_442__hi
	c16_443__hi
	c16_444__hi
	c16_445__hi
	c16_446__hi
	c16_447__hi
	c16_448__hi
	c16_449__hi
	c16_450__hi
	c16_451__hi
	c16_452__hi
	c16_453__hi
	c16_454__hi
	c16_455__hi
	c16_456__hi
	c16_457__hi
	c16_458__hi
	c16_459__hi
	c16_460__hi
	c16_461__hi
	c16_462__hi
	c16_463__hi
	c16_464__hi
	c16_465__hi
	c16_466__hi
	c16_467__hi
	c16_468__hi
	c16_469__hi
	c16_470__hi
	c16_471__hi
	c16_472__hi
	c16_473__hi
	c16_474__hi
	c16_475__hi
	c16_476__hi
	c16_477__hi
	c16_478__hi
	c16_479__hi
	c16_480__hi
	c16_481__hi
	c16_482__hi
	c16_483__hi
	c16_484__hi
	c16_485__hi
	c16_486__hi
	c16_487__hi
	c16_488__hi
	c16_489__hi
	c16_490__hi
	c16_491__hi
	c16_492__hi
	c16_493__hi
	c16_494__hi
	c16_495__hi
	c16_496__hi
	c16_497__hi
	c16_498__hi
	c16_499__hi
	c16_500__hi
	c16_501__hi
	c16_502__hi
	c16_503__hi
	c16_504__hi
	c16_505__hi
	c16_506__hi
	c16_507__hi
	c16_508__hi
	c16_509__hi
	c16_510__hi
	c16_511__hi
	c16_512__hi
	c16_513__hi
	c16_514__hi
	c16_515__hi
	c16_516__hi
	c16_517__hi
	c16_518__hi
	c16_519__hi
	c16_520__hi
	c16_521__hi
	c16_522__hi
	c16_523__hi
	c16_524__hi
	c16_525__hi
	c16_526__hi
	c16_527__hi
	c16_528__hi
	c16_529__hi
	c16_530__hi
	c16_531__hi
	c16_532__hi
	c16_533__hi
	c16_534__hi
	c16_535__hi
	c16_536__hi
	c16_537__hi
	c16_538__hi
	c16_539__hi
	c16_540__hi
	c16_541__hi
	c16_542__hi
	c16_543__hi
	c16_544__hi
	c16_545__hi
	c16_546__hi
	c16_547__hi
	c16_548__hi
	c16_549__hi
	c16_550__hi
	c16_551__hi
	c16_552__hi
	c16_553__hi
	c16_554__hi
	c16_555__hi
	c16_556__hi
	c16_557__hi
	c16_558__hi
	c16_559__hi
	c16_560__hi
	c16_561__hi
	c16_562__hi
	c16_563__hi
	c16_564__hi
	c16_565__hi
	c16_566__hi
	c16_567__hi
	c16_568__hi
	c16_569__hi
	c16_570__hi
	c16_571__hi
	c16_572__hi
	c16_573__hi
	c16_574__hi
	c16_575__hi
	c16_576__hi
	c17_19_1__hi
	c17_19_2__hi
	c17_19_3__hi
	c17_19_4__hi
	c17_19_5__hi
	c17_19_6__hi
	c17_19_7__hi
	c17_19_8__hi
	c17_19_9__hi
	c17_19_10__hi
	c17_19_11__hi
	c17_19_12__hi
	c17_19_13__hi
	c17_19_14__hi
	c17_19_15__hi
	c17_19_16__hi
	c17_19_17__hi
	c17_19_18__hi
	c17_19_19__hi
	c17_19_20__hi
	c17_19_21__hi
	c17_19_22__hi
	c17_19_23__hi
	c17_19_24__hi
	c17_19_25__hi
	c17_19_26__hi
	c17_19_27__hi
	c17_19_28__hi
	c17_19_29__hi
	c17_19_30__hi
	c17_19_31__hi
	c17_19_32__hi
	c17_19_33__hi
	c17_19_34__hi
	c17_19_35__hi
	c17_19_36__hi
	c17_19_37__hi
	c17_19_38__hi
	c17_19_39__hi
	c17_19_40__hi
	c17_19_41__hi
	c17_19_42__hi
	c17_19_43__hi
	c17_19_44__hi
	c17_19_45__hi
	c17_19_46__hi
	c17_19_47__hi
	c17_19_48__hi
	c17_19_49__hi
	c17_19_50__hi
	c17_19_51__hi
	c17_19_52__hi
	c17_19_53__hi
	c17_19_54__hi
	c17_19_55__hi
	c17_19_56__hi
	c17_19_57__hi
	c17_19_58__hi
	c17_19_59__hi
	c17_19_60__hi
	c17_19_61__hi
	c17_19_62__hi
	c17_19_63__hi
	c17_19_64__hi
	c17_19_65__hi
	c17_19_66__hi
	c17_19_67__hi
	c17_19_68__hi
	c17_19_69__hi
	c17_19_70__hi
	c17_19_71__hi
	c17_19_72__hi
	c17_19_73__hi
	c17_19_74__hi
	c17_19_75__hi
	c17_19_76__hi
	c17_19_77__hi
	c17_19_78__hi
	c17_19_79__hi
	c17_19_80__hi
	c17_19_81__hi
	c17_19_82__hi
	c17_19_83__hi
	c17_19_84__hi
	c17_19_85__hi
	c17_19_86__hi
	c17_19_87__hi
	c17_19_88__hi
	c17_19_89__hi
	c17_19_90__hi
	c17_19_91__hi
	c17_19_92__hi
	c17_19_93__hi
	c17_19_94__hi
	c17_19_95__hi
	c17_19_96__hi
	c17_19_97__hi
	c17_19_98__hi
	c17_19_99__hi
	c17_19_100__hi
	c17_19_101__hi
	c17_19_102__hi
	c17_19_103__hi
	c17_19_104__hi
	c17_19_105__hi
	c17_19_106__hi
	c17_19_107__hi
	c17_19_108__hi
	c17_19_109__hi
	c17_19_110__hi
	c17_19_111__hi
	c17_19_112__hi
	c17_19_113__hi
	c17_19_114__hi
	c17_19_115__hi
	c17_19_116__hi
	c17_19_117__hi
	c17_19_118__hi
	c17_19_119__hi
	c17_19_120__hi
	c17_19_121__hi
	c17_19_122__hi
	c17_19_123__hi
	c17_19_124__hi
	c17_19_125__hi
	c17_19_126__hi
	c17_19_127__hi
	c17_19_128__hi
	c17_19_129__hi
	c17_19_130__hi
	c17_19_131__hi
	c17_19_132__hi
	c17_19_133__hi
	c17_19_134__hi
	c17_19_135__hi
	c17_19_136__hi
	c17_19_137__hi
	c17_19_138__hi
	c17_19_139__hi
	c17_19_140__hi
	c17_19_141__hi
	c17_19_142__hi
	c17_19_143__hi
	c17_19_144__hi
	c17_19_145__hi
	c17_19_146__hi
	c17_19_147__hi
	c17_19_148__hi
	c17_19_149__hi
	c17_19_150__hi
	c17_19_151__hi
	c17_19_152__hi
	c17_19_153__hi
	c17_19_154__hi
	c17_19_155__hi
	c17_19_156__hi
	c17_19_157__hi
	c17_19_158__hi
	c17_19_159__hi
	c17_19_160__hi
	c17_19_161__hi
	c17_19_162__hi
	c17_19_163__hi
	c17_19_164__hi
	c17_19_165__hi
	c17_19_166__hi
	c17_19_167__hi
	c17_19_168__hi
	c17_19_169__hi
	c17_19_170__hi
	c17_19_171__hi
	c17_19_172__hi
	c17_19_173__hi
	c17_19_174__hi
	c17_19_175__hi
	c17_19_176__hi
	c17_19_177__hi
	c17_19_178__hi
	c17_19_179__hi
	c17_19_180__hi
	c17_19_181__hi
	c17_19_182__hi
	c17_19_183__hi
	c17_19_184__hi
	c17_19_185__hi
	c17_19_186__hi
	c17_19_187__hi
	c17_19_188__hi
	c17_19_189__hi
	c17_19_190__hi
	c17_19_191__hi
	c17_19_192__hi
	c17_19_193__hi
	c17_19_194__hi
	c17_19_195__hi
	c17_19_196__hi
	c17_19_197__hi
	c17_19_198__hi
	c17_19_199__hi
	c17_19_200__hi
	c17_19_201__hi
	c17_19_202__hi
	c17_19_203__hi
	c17_19_204__hi
	c17_19_205__hi
	c17_19_206__hi
	c17_19_207__hi
	c17_19_208__hi
	c17_19_209__hi
	c17_19_210__hi
	c17_19_211__hi
	c17_19_212__hi
	c17_19_213__hi
	c17_19_214__hi
	c17_19_215__hi
	c17_19_216__hi
	c17_19_217__hi
	c17_19_218__hi
	c17_19_219__hi
	c17_19_220__hi
	c17_19_221__hi
	c17_19_222__hi
	c17_19_223__hi
	c17_19_224__hi
	c17_19_225__hi
	c17_19_226__hi
	c17_19_227__hi
	c17_19_228__hi
	c17_19_229__hi
	c17_19_230__hi
	c17_19_231__hi
	c17_19_232__hi
	c17_19_233__hi
	c17_19_234__hi
	c17_19_235__hi
	c17_19_236__hi
	c17_19_237__hi
	c17_19_238__hi
	c17_19_239__hi
	c17_19_240__hi
	c17_19_241__hi
	c17_19_242__hi
	c17_19_243__hi
	c17_19_244__hi
	c17_19_245__hi
	c17_19_246__hi
	c17_19_247__hi
	c17_19_248__hi
	c17_19_249__hi
	c17_19_250__hi
	c17_19_251__hi
	c17_19_252__hi
	c17_19_253__hi
	c17_19_254__hi
	c17_19_255__hi
	c17_19_256__hi
	c17_19_257__hi
	c17_19_258__hi
	c17_19_259__hi
	c17_19_260__hi
	c17_19_261__hi
	c17_19_262__hi
	c17_19_263__hi
	c17_19_264__hi
	c17_19_265__hi
	c17_19_266__hi
	c17_19_267__hi
	c17_19_268__hi
	c17_19_269__hi
	c17_19_270__hi
	c17_19_271__hi
	c17_19_272__hi
	c17_19_273__hi
	c17_19_274__hi
	c17_19_275__hi
	c17_19_276__hi
	c17_19_277__hi
	c17_19_278__hi
	c17_19_279__hi
	c17_19_280__hi
	c17_19_281__hi
	c17_19_282__hi
	c17_19_283__hi
	c17_19_284__hi
	c17_19_285__hi
	c17_19_286__hi
	c17_19_287__hi
	c17_19_288__hi
	c21_22_1__hi
	c21_22_2__hi
	c21_22_3__hi
	c21_22_4__hi
	c21_22_5__hi
	c21_22_6__hi
	c21_22_7__hi
	c21_22_8__hi
	c21_22_9__hi
	c21_22_10__hi
	c21_22_11__hi
	c21_22_12__hi
	c21_22_13__hi
	c21_22_14__hi
	c21_22_15__hi
	c21_22_16__hi
	c21_22_17__hi
	c21_22_18__hi
	c21_22_19__hi
	c21_22_20__hi
	c21_22_21__hi
	c21_22_22__hi
	c21_22_23__hi
	c21_22_24__hi
	c21_22_25__hi
	c21_22_26__hi
	c21_22_27__hi
	c21_22_28__hi
	c21_22_29__hi
	c21_22_30__hi
	c21_22_31__hi
	c21_22_32__hi
	c21_22_33__hi
	c21_22_34__hi
	c21_22_35__hi
	c21_22_36__hi
	c21_22_37__hi
	c21_22_38__hi
	c21_22_39__hi
	c21_22_40__hi
	c21_22_41__hi
	c21_22_42__hi
	c21_22_43__hi
	c21_22_44__hi
	c21_22_45__hi
	c21_22_46__hi
	c21_22_47__hi
	c21_22_48__hi
	c21_22_49__hi
	c21_22_50__hi
	c21_22_51__hi
	c21_22_52__hi
	c21_22_53__hi
	c21_22_54__hi
	c21_22_55__hi
	c21_22_56__hi
	c21_22_57__hi
	c21_22_58__hi
	c21_22_59__hi
	c21_22_60__hi
	c21_22_61__hi
	c21_22_62__hi
	c21_22_63__hi
	c21_22_64__hi
	c21_22_65__hi
	c21_22_66__hi
	c21_22_67__hi
	c21_22_68__hi
	c21_22_69__hi
	c21_22_70__hi
	c21_22_71__hi
	c21_22_72__hi
	c21_22_73__hi
	c21_22_74__hi
	c21_22_75__hi
	c21_22_76__hi
	c21_22_77__hi
	c21_22_78__hi
	c21_22_79__hi
	c21_22_80__hi
	c21_22_81__hi
	c21_22_82__hi
	c21_22_83__hi
	c21_22_84__hi
	c21_22_85__hi
	c21_22_86__hi
	c21_22_87__hi
	c21_22_88__hi
	c21_22_89__hi
	c21_22_90__hi
	c21_22_91__hi
	c21_22_92__hi
	c21_22_93__hi
	c21_22_94__hi
	c21_22_95__hi
	c21_22_96__hi
	c21_22_97__hi
	c21_22_98__hi
	c21_22_99__hi
	c21_22_100__hi
	c21_22_101__hi
	c21_22_102__hi
	c21_22_103__hi
	c21_22_104__hi
	c21_22_105__hi
	c21_22_106__hi
	c21_22_107__hi
	c21_22_108__hi
	c21_22_109__hi
	c21_22_110__hi
	c21_22_111__hi
	c21_22_112__hi
	c21_22_113__hi
	c21_22_114__hi
	c21_22_115__hi
	c21_22_116__hi
	c21_22_117__hi
	c21_22_118__hi
	c21_22_119__hi
	c21_22_120__hi
	c21_22_121__hi
	c21_22_122__hi
	c21_22_123__hi
	c21_22_124__hi
	c21_22_125__hi
	c21_22_126__hi
	c21_22_127__hi
	c21_22_128__hi
	c21_22_129__hi
	c21_22_130__hi
	c21_22_131__hi
	c21_22_132__hi
	c21_22_133__hi
	c21_22_134__hi
	c21_22_135__hi
	c21_22_136__hi
	c21_22_137__hi
	c21_22_138__hi
	c21_22_139__hi
	c21_22_140__hi
	c21_22_141__hi
	c21_22_142__hi
	c21_22_143__hi
	c21_22_144__hi
	c21_22_145__hi
	c21_22_146__hi
	c21_22_147__hi
	c21_22_148__hi
	c21_22_149__hi
	c21_22_150__hi
	c21_22_151__hi
	c21_22_152__hi
	c21_22_153__hi
	c21_22_154__hi
	c21_22_155__hi
	c21_22_156__hi
	c21_22_157__hi
	c21_22_158__hi
	c21_22_159__hi
	c21_22_160__hi
	c21_22_161__hi
	c21_22_162__hi
	c21_22_163__hi
	c21_22_164__hi
	c21_22_165__hi
	c21_22_166__hi
	c21_22_167__hi
	c21_22_168__hi
	c21_22_169__hi
	c21_22_170__hi
	c21_22_171__hi
	c21_22_172__hi
	c21_22_173__hi
	c21_22_174__hi
	c21_22_175__hi
	c21_22_176__hi
	c21_22_177__hi
	c21_22_178__hi
	c21_22_179__hi
	c21_22_180__hi
	c21_22_181__hi
	c21_22_182__hi
	c21_22_183__hi
	c21_22_184__hi
	c21_22_185__hi
	c21_22_186__hi
	c21_22_187__hi
	c21_22_188__hi
	c21_22_189__hi
	c21_22_190__hi
	c21_22_191__hi
	c21_22_192__hi
	c21_22_193__hi
	c21_22_194__hi
	c21_22_195__hi
	c21_22_196__hi
	c21_22_197__hi
	c21_22_198__hi
	c21_22_199__hi
	c21_22_200__hi
	c21_22_201__hi
	c21_22_202__hi
	c21_22_203__hi
	c21_22_204__hi
	c21_22_205__hi
	c21_22_206__hi
	c21_22_207__hi
	c21_22_208__hi
	c21_22_209__hi
	c21_22_210__hi
	c21_22_211__hi
	c21_22_212__hi
	c21_22_213__hi
	c21_22_214__hi
	c21_22_215__hi
	c21_22_216__hi
	c21_22_217__hi
	c21_22_218__hi
	c21_22_219__hi
	c21_22_220__hi
	c21_22_221__hi
	c21_22_222__hi
	c21_22_223__hi
	c21_22_224__hi
	c21_22_225__hi
	c21_22_226__hi
	c21_22_227__hi
	c21_22_228__hi
	c21_22_229__hi
	c21_22_230__hi
	c21_22_231__hi
	c21_22_232__hi
	c21_22_233__hi
	c21_22_234__hi
	c21_22_235__hi
	c21_22_236__hi
	c21_22_237__hi
	c21_22_238__hi
	c21_22_239__hi
	c21_22_240__hi
	c21_22_241__hi
	c21_22_242__hi
	c21_22_243__hi
	c21_22_244__hi
	c21_22_245__hi
	c21_22_246__hi
	c21_22_247__hi
	c21_22_248__hi
	c21_22_249__hi
	c21_22_250__hi
	c21_22_251__hi
	c21_22_252__hi
	c21_22_253__hi
	c21_22_254__hi
	c21_22_255__hi
	c21_22_256__hi
	c21_22_257__hi
	c21_22_258__hi
	c21_22_259__hi
	c21_22_260__hi
	c21_22_261__hi
	c21_22_262__hi
	c21_22_263__hi
	c21_22_264__hi
	c21_22_265__hi
	c21_22_266__hi
	c21_22_267__hi
	c21_22_268__hi
	c21_22_269__hi
	c21_22_270__hi
	c21_22_271__hi
	c21_22_272__hi
	c21_22_273__hi
	c21_22_274__hi
	c21_22_275__hi
	c21_22_276__hi
	c21_22_277__hi
	c21_22_278__hi
	c21_22_279__hi
	c21_22_280__hi
	c21_22_281__hi
	c21_22_282__hi
	c21_22_283__hi
	c21_22_284__hi
	c21_22_285__hi
	c21_22_286__hi
	c21_22_287__hi
	c21_22_288__hi
	c24_25_1__hi
	c24_25_2__hi
	c24_25_3__hi
	c24_25_4__hi
	c24_25_5__hi
	c24_25_6__hi
	c24_25_7__hi
	c24_25_8__hi
	c24_25_9__hi
	c24_25_10__hi
	c24_25_11__hi
	c24_25_12__hi
	c24_25_13__hi
	c24_25_14__hi
	c24_25_15__hi
	c24_25_16__hi
	c24_25_17__hi
	c24_25_18__hi
	c24_25_19__hi
	c24_25_20__hi
	c24_25_21__hi
	c24_25_22__hi
	c24_25_23__hi
	c24_25_24__hi
	c24_25_25__hi
	c24_25_26__hi
	c24_25_27__hi
	c24_25_28__hi
	c24_25_29__hi
	c24_25_30__hi
	c24_25_31__hi
	c24_25_32__hi
	c24_25_33__hi
	c24_25_34__hi
	c24_25_35__hi
	c24_25_36__hi
	c24_25_37__hi
	c24_25_38__hi
	c24_25_39__hi
	c24_25_40__hi
	c24_25_41__hi
	c24_25_42__hi
	c24_25_43__hi
	c24_25_44__hi
	c24_25_45__hi
	c24_25_46__hi
	c24_25_47__hi
	c24_25_48__hi
	c24_25_49__hi
	c24_25_50__hi
	c24_25_51__hi
	c24_25_52__hi
	c24_25_53__hi
	c24_25_54__hi
	segment_side_1__hi
	segment_side_2__hi
	segment_side_3__hi
	segment_side_4__hi
	segment_side_5__hi
	segment_side_6__hi
	segment_side_7__hi
	segment_side_8__hi
	segment_side_9__hi
	segment_side_10__hi
	segment_side_11__hi
	segment_side_12__hi
	segment_side_13__hi
	segment_side_14__hi
	segment_side_15__hi
	segment_side_16__hi
	segment_side_17__hi
	segment_side_18__hi
	segment_side_19__hi
	segment_side_20__hi
	segment_side_21__hi
	segment_side_22__hi
	segment_side_23__hi
	segment_side_24__hi
	segment_side_25__hi
	segment_side_26__hi
	segment_side_27__hi
	segment_side_28__hi
	segment_side_29__hi
	segment_side_30__hi
	segment_side_31__hi
	segment_side_32__hi
	segment_side_33__hi
	segment_side_34__hi
	segment_side_35__hi
	segment_side_36__hi
	segment_side_37__hi
	segment_side_38__hi
	segment_side_39__hi
	segment_side_40__hi
	segment_side_41__hi
	segment_side_42__hi
	segment_side_43__hi
	segment_side_44__hi
	segment_side_45__hi
	segment_side_46__hi
	segment_side_47__hi
	segment_side_48__hi
	segment_side_49__hi
	segment_side_50__hi
	segment_side_51__hi
	segment_side_52__hi
	segment_side_53__hi
	segment_side_54__hi
	segment_side_55__hi
	segment_side_56__hi
	segment_side_57__hi
	segment_side_58__hi
	segment_side_59__hi
	segment_side_60__hi
	segment_side_61__hi
	segment_side_62__hi
	segment_side_63__hi
	segment_side_64__hi
	segment_side_65__hi
	segment_side_66__hi
	segment_side_67__hi
	segment_side_68__hi
	segment_side_69__hi
	segment_side_70__hi
	segment_side_71__hi
	segment_side_72__hi
	segment_side_73__hi
	segment_side_74__hi
	segment_side_75__hi
	segment_side_76__hi
	segment_side_77__hi
	segment_side_78__hi
	segment_side_79__hi
	segment_side_80__hi
	segment_side_81__hi
	segment_side_82__hi
	segment_side_83__hi
	segment_side_84__hi
	segment_side_85__hi
	segment_side_86__hi
	segment_side_87__hi
	segment_side_88__hi
	segment_side_89__hi
	segment_side_90__hi
	segment_side_91__hi
	segment_side_92__hi
	segment_side_93__hi
	segment_side_94__hi
	segment_side_95__hi
	segment_side_96__hi
	segment_side_97__hi
	segment_side_98__hi
	segment_side_99__hi
	segment_side_100__hi
	segment_side_101__hi
	segment_side_102__hi
	segment_side_103__hi
	segment_side_104__hi
	segment_side_105__hi
	segment_side_106__hi
	segment_side_107__hi
	segment_side_108__hi
	segment_side_109__hi
	segment_side_110__hi
	segment_side_111__hi
	segment_side_112__hi
	segment_side_113__hi
	segment_side_114__hi
	segment_side_115__hi
	segment_side_116__hi
	segment_side_117__hi
	segment_side_118__hi
	segment_side_119__hi
	segment_side_120__hi
	segment_side_121__hi
	segment_side_122__hi
	segment_side_123__hi
	segment_side_124__hi
	segment_side_125__hi
	segment_side_126__hi
	segment_side_127__hi
	segment_side_128__hi
	segment_side_129__hi
	segment_side_130__hi
	segment_side_131__hi
	segment_side_132__hi
	segment_side_133__hi
	segment_side_134__hi
	segment_side_135__hi
	segment_side_136__hi
	segment_side_137__hi
	segment_side_138__hi
	segment_side_139__hi
	segment_side_140__hi
	segment_side_141__hi
	segment_side_142__hi
	segment_side_143__hi
	segment_side_144__hi
	segment_side_145__hi
	segment_side_146__hi
	segment_side_147__hi
	segment_side_148__hi
	segment_side_149__hi
	segment_side_150__hi
	segment_side_151__hi
	segment_side_152__hi
	segment_side_153__hi
	segment_side_154__hi
	segment_side_155__hi
	segment_side_156__hi
	segment_side_157__hi
	segment_side_158__hi
	segment_side_159__hi
	segment_side_160__hi
	segment_side_161__hi
	segment_side_162__hi
	segment_side_163__hi
	segment_side_164__hi
	segment_side_165__hi
	segment_side_166__hi
	segment_side_167__hi
	segment_side_168__hi
	segment_side_169__hi
	segment_side_170__hi
	segment_side_171__hi
	segment_side_172__hi
	segment_side_173__hi
	segment_side_174__hi
	segment_side_175__hi
	segment_side_176__hi
	segment_side_177__hi
	segment_side_178__hi
	segment_side_179__hi
	segment_side_180__hi
	segment_side_181__hi
	segment_side_182__hi
	segment_side_183__hi
	segment_side_184__hi
	segment_side_185__hi
	segment_side_186__hi
	segment_side_187__hi
	segment_side_188__hi
	segment_side_189__hi
	segment_side_190__hi
	segment_side_191__hi
	segment_side_192__hi
	segment_side_193__hi
	segment_side_194__hi
	segment_side_195__hi
	segment_side_196__hi
	segment_side_197__hi
	segment_side_198__hi
	segment_side_199__hi
	segment_side_200__hi
	segment_side_201__hi
	segment_side_202__hi
	segment_side_203__hi
	segment_side_204__hi
	segment_side_205__hi
	segment_side_206__hi
	segment_side_207__hi
	segment_side_208__hi
	segment_side_209__hi
	segment_side_210__hi
	segment_side_211__hi
	segment_side_212__hi
	segment_side_213__hi
	segment_side_214__hi
	segment_side_215__hi
	segment_side_216__hi
	segment_side_217__hi
	segment_side_218__hi
	segment_side_219__hi
	segment_side_220__hi
	segment_side_221__hi
	segment_side_222__hi
	segment_side_223__hi
	segment_side_224__hi
	segment_side_225__hi
	segment_side_226__hi
	segment_side_227__hi
	segment_side_228__hi
	segment_side_229__hi
	segment_side_230__hi
	segment_side_231__hi
	segment_side_232__hi
	segment_side_233__hi
	segment_side_234__hi
	segment_side_235__hi
	segment_side_236__hi
	segment_side_237__hi
	segment_side_238__hi
	segment_side_239__hi
	segment_side_240__hi
	segment_side_241__hi
	segment_side_242__hi
	segment_side_243__hi
	segment_side_244__hi
	segment_side_245__hi
	segment_side_246__hi
	segment_side_247__hi
	segment_side_248__hi
	segment_side_249__hi
	segment_side_250__hi
	segment_side_251__hi
	segment_side_252__hi
	segment_side_253__hi
	segment_side_254__hi
	segment_side_255__hi
	segment_side_256__hi
	segment_side_257__hi
	segment_side_258__hi
	segment_side_259__hi
	segment_side_260__hi
	segment_side_261__hi
	segment_side_262__hi
	segment_side_263__hi
	segment_side_264__hi
	segment_side_265__hi
	segment_side_266__hi
	segment_side_267__hi
	segment_side_268__hi
	segment_side_269__hi
	segment_side_270__hi
	segment_side_271__hi
	segment_side_272__hi
	segment_side_273__hi
	segment_side_274__hi
	segment_side_275__hi
	segment_side_276__hi
	segment_side_277__hi
	segment_side_278__hi
	segment_side_279__hi
	segment_side_280__hi
	segment_side_281__hi
	segment_side_282__hi
	segment_side_283__hi
	segment_side_284__hi
	segment_side_285__hi
	segment_side_286__hi
	segment_side_287__hi
	segment_side_288__hi
	c10_select_1__hi
	c10_select_2__hi
	c10_select_3__hi
	c10_select_4__hi
	c10_select_5__hi
	c10_select_6__hi
	c10_select_7__hi
	c10_select_8__hi
	c10_select_9__hi
	c10_select_10__hi
	c10_select_11__hi
	c10_select_12__hi
	c13_predict_0_1_0_0_
	c13_predict_0_1_0_1_
	c13_predict_0_1_0_2_
	c13_predict_0_1_0_3_
	c13_predict_0_1_1_1_
	c13_predict_0_1_1_2_
	c13_predict_0_1_1_3_
	c13_predict_0_1_2_2_
	c13_predict_0_1_2_3_
	c13_predict_0_1_3_3_
	c13_predict_0_2_0_0_
	c13_predict_0_2_0_1_
	c13_predict_0_2_0_2_
	c13_predict_0_2_0_3_
	c13_predict_0_2_1_1_
	c13_predict_0_2_1_2_
	c13_predict_0_2_1_3_
	c13_predict_0_2_2_2_
	c13_predict_0_2_2_3_
	c13_predict_0_2_3_3_
	c13_predict_1_1_0_0_
	c13_predict_1_1_0_1_
	c13_predict_1_1_0_2_
	c13_predict_1_1_0_3_
	c13_predict_1_1_1_1_
	c13_predict_1_1_1_2_
	c13_predict_1_1_1_3_
	c13_predict_1_1_2_2_
	c13_predict_1_1_2_3_
	c13_predict_1_1_3_3_
	c13_predict_1_2_0_0_
	c13_predict_1_2_0_1_
	c13_predict_1_2_0_2_
	c13_predict_1_2_0_3_
	c13_predict_1_2_1_1_
	c13_predict_1_2_1_2_
	c13_predict_1_2_1_3_
	c13_predict_1_2_2_2_
	c13_predict_1_2_2_3_
	c13_predict_1_2_3_3_
	c13_predict_2_1_0_0_
	c13_predict_2_1_0_1_
	c13_predict_2_1_0_2_
	c13_predict_2_1_0_3_
	c13_predict_2_1_1_1_
	c13_predict_2_1_1_2_
	c13_predict_2_1_1_3_
	c13_predict_2_1_2_2_
	c13_predict_2_1_2_3_
	c13_predict_2_1_3_3_
	c13_predict_2_2_0_0_
	c13_predict_2_2_0_1_
	c13_predict_2_2_0_2_
	c13_predict_2_2_0_3_
	c13_predict_2_2_1_1_
	c13_predict_2_2_1_2_
	c13_predict_2_2_1_3_
	c13_predict_2_2_2_2_
	c13_predict_2_2_2_3_
	c13_predict_2_2_3_3_
	c13_prior_inverse_0_1_0_0_
	c13_prior_inverse_0_1_0_1_
	c13_prior_inverse_0_1_0_2_
	c13_prior_inverse_0_1_0_3_
	c13_prior_inverse_0_1_1_1_
	c13_prior_inverse_0_1_1_2_
	c13_prior_inverse_0_1_1_3_
	c13_prior_inverse_0_1_2_2_
	c13_prior_inverse_0_1_2_3_
	c13_prior_inverse_0_1_3_3_
	c13_prior_inverse_0_2_0_0_
	c13_prior_inverse_0_2_0_1_
	c13_prior_inverse_0_2_0_2_
	c13_prior_inverse_0_2_0_3_
	c13_prior_inverse_0_2_1_1_
	c13_prior_inverse_0_2_1_2_
	c13_prior_inverse_0_2_1_3_
	c13_prior_inverse_0_2_2_2_
	c13_prior_inverse_0_2_2_3_
	c13_prior_inverse_0_2_3_3_
	c13_prior_inverse_1_1_0_0_
	c13_prior_inverse_1_1_0_1_
	c13_prior_inverse_1_1_0_2_
	c13_prior_inverse_1_1_0_3_
	c13_prior_inverse_1_1_1_1_
	c13_prior_inverse_1_1_1_2_
	c13_prior_inverse_1_1_1_3_
	c13_prior_inverse_1_1_2_2_
	c13_prior_inverse_1_1_2_3_
	c13_prior_inverse_1_1_3_3_
	c13_prior_inverse_1_2_0_0_
	c13_prior_inverse_1_2_0_1_
	c13_prior_inverse_1_2_0_2_
	c13_prior_inverse_1_2_0_3_
	c13_prior_inverse_1_2_1_1_
	c13_prior_inverse_1_2_1_2_
	c13_prior_inverse_1_2_1_3_
	c13_prior_inverse_1_2_2_2_
	c13_prior_inverse_1_2_2_3_
	c13_prior_inverse_1_2_3_3_
	c13_prior_inverse_2_1_0_0_
	c13_prior_inverse_2_1_0_1_
	c13_prior_inverse_2_1_0_2_
	c13_prior_inverse_2_1_0_3_
	c13_prior_inverse_2_1_1_1_
	c13_prior_inverse_2_1_1_2_
	c13_prior_inverse_2_1_1_3_
	c13_prior_inverse_2_1_2_2_
	c13_prior_inverse_2_1_2_3_
	c13_prior_inverse_2_1_3_3_
	c13_prior_inverse_2_2_0_0_
	c13_prior_inverse_2_2_0_1_
	c13_prior_inverse_2_2_0_2_
	c13_prior_inverse_2_2_0_3_
	c13_prior_inverse_2_2_1_1_
	c13_prior_inverse_2_2_1_2_
	c13_prior_inverse_2_2_1_3_
	c13_prior_inverse_2_2_2_2_
	c13_prior_inverse_2_2_2_3_
	c13_prior_inverse_2_2_3_3_
	lift_1_
	lift_2_
	lift_3_
	lift_4_
	lift_5_
	lift_6_
	lift_7_
	lift_8_
	lift_9_
	lift_10_
	lift_11_
	lift_12_
	lift_13_
	lift_14_
	lift_15_
	lift_16_
	lift_17_
	lift_18_
	lift_19_
	lift_20_
	lift_21_
	lift_22_
	lift_23_
	lift_24_
	lift_25_
	lift_26_
	lift_27_
	lift_28_
	lift_29_
	lift_30_
	lift_31_
	lift_32_
	lift_33_
	lift_34_
	lift_35_
	lift_36_
	lift_37_
	lift_38_
	lift_39_
	lift_40_
	lift_41_
	lift_42_
	c10_14_update_1_
	c10_14_update_2_
	c10_14_update_3_
	c10_14_update_4_
	c10_14_update_5_
	c10_14_update_6_
	c10_14_update_7_
	c10_14_update_8_
	c10_14_update_9_
	c10_14_update_10_
	c10_14_update_11_
	c10_14_update_12_
	c10_14_update_13_
	c10_14_update_14_
	c10_14_update_15_
	c10_14_update_16_
	c10_14_update_17_
	c10_14_update_18_
	c10_14_update_19_
	c10_14_update_20_
	c10_14_update_21_
	c10_14_update_22_
	c10_14_update_23_
	c10_14_update_24_
	c10_14_update_25_
	c10_14_update_26_
	c10_14_update_27_
	c10_14_update_28_
	c10_14_update_29_
	c10_14_update_30_
	c10_14_update_31_
	c10_14_update_32_
	c10_14_update_33_
	c10_14_update_34_
	c10_14_update_35_
	c10_14_update_36_
	c10_14_update_37_
	c10_14_update_38_
	c10_14_update_39_
	c10_14_update_40_
	c10_14_update_41_
	c10_14_update_42_
	c10_14_update_43_
	c10_14_update_44_
	c10_14_update_45_
	c10_14_update_46_
	c10_14_update_47_
	c10_14_update_48_
	c10_14_update_49_
	c10_14_update_50_
	c10_14_update_51_
	c10_14_update_52_
	c10_14_update_53_
	c10_14_update_54_
	c10_14_update_55_
	c10_14_update_56_
	c10_14_update_57_
	c10_14_update_58_
	c10_14_update_59_
	c10_14_update_60_
	obj;

BINARY VARIABLES
	mu_0_1_2_
	mu_0_1_3_
	mu_0_1_4_
	mu_0_1_6_
	mu_0_1_7_
	mu_0_1_8_
	mu_0_1_9_
	mu_0_1_11_
	mu_0_1_12_
	mu_0_1_14_
	mu_0_1_16_
	mu_0_1_17_
	mu_0_1_19_
	mu_0_1_22_
	mu_0_1_23_
	mu_0_1_24_
	mu_0_1_26_
	mu_0_1_27_
	mu_0_1_28_
	mu_0_1_29_
	mu_0_1_31_
	mu_0_1_32_
	mu_0_1_34_
	mu_0_1_36_
	mu_0_1_37_
	mu_0_1_39_
	mu_0_2_1_
	mu_0_2_2_
	mu_0_2_3_
	mu_0_2_4_
	mu_0_2_6_
	mu_0_2_7_
	mu_0_2_8_
	mu_0_2_9_
	mu_0_2_11_
	mu_0_2_12_
	mu_0_2_14_
	mu_0_2_16_
	mu_0_2_17_
	mu_0_2_19_
	mu_0_2_21_
	mu_0_2_22_
	mu_0_2_23_
	mu_0_2_24_
	mu_0_2_26_
	mu_0_2_27_
	mu_0_2_28_
	mu_0_2_29_
	mu_0_2_31_
	mu_0_2_32_
	mu_0_2_34_
	mu_0_2_36_
	mu_0_2_37_
	mu_0_2_39_
	mu_0_1_0_
	mu_0_1_1_
	mu_0_1_5_
	mu_0_1_10_
	mu_0_1_13_
	mu_0_1_15_
	mu_0_1_18_
	mu_0_1_20_
	mu_0_1_21_
	mu_0_1_25_
	mu_0_1_30_
	mu_0_1_33_
	mu_0_1_35_
	mu_0_1_38_
	mu_0_2_0_
	mu_0_2_5_
	mu_0_2_10_
	mu_0_2_13_
	mu_0_2_15_
	mu_0_2_18_
	mu_0_2_20_
	mu_0_2_25_
	mu_0_2_30_
	mu_0_2_33_
	mu_0_2_35_
	mu_0_2_38_
	phi_bar_0_1_0_2_0_
	phi_bar_0_1_0_2_1_
	phi_bar_0_1_0_2_2_
	phi_bar_0_1_0_2_3_
	phi_bar_0_1_0_3_0_
	phi_bar_0_1_0_3_1_
	phi_bar_0_1_0_3_2_
	phi_bar_0_1_0_3_3_
	phi_bar_0_1_0_4_0_
	phi_bar_0_1_0_4_1_
	phi_bar_0_1_0_4_2_
	phi_bar_0_1_0_4_3_
	phi_bar_0_1_0_6_0_
	phi_bar_0_1_0_6_1_
	phi_bar_0_1_0_6_2_
	phi_bar_0_1_0_6_3_
	phi_bar_0_1_0_7_0_
	phi_bar_0_1_0_7_1_
	phi_bar_0_1_0_7_2_
	phi_bar_0_1_0_7_3_
	phi_bar_0_1_0_9_0_
	phi_bar_0_1_0_9_1_
	phi_bar_0_1_0_9_2_
	phi_bar_0_1_0_9_3_
	phi_bar_0_1_0_11_0_
	phi_bar_0_1_0_11_1_
	phi_bar_0_1_0_11_2_
	phi_bar_0_1_0_11_3_
	phi_bar_0_1_0_12_0_
	phi_bar_0_1_0_12_1_
	phi_bar_0_1_0_12_2_
	phi_bar_0_1_0_12_3_
	phi_bar_0_1_0_14_0_
	phi_bar_0_1_0_14_1_
	phi_bar_0_1_0_14_2_
	phi_bar_0_1_0_14_3_
	phi_bar_0_1_0_16_0_
	phi_bar_0_1_0_16_1_
	phi_bar_0_1_0_16_2_
	phi_bar_0_1_0_16_3_
	phi_bar_0_1_0_17_0_
	phi_bar_0_1_0_17_1_
	phi_bar_0_1_0_17_2_
	phi_bar_0_1_0_17_3_
	phi_bar_0_1_0_19_0_
	phi_bar_0_1_0_19_1_
	phi_bar_0_1_0_19_2_
	phi_bar_0_1_0_19_3_
	phi_bar_0_1_0_22_0_
	phi_bar_0_1_0_22_1_
	phi_bar_0_1_0_22_2_
	phi_bar_0_1_0_22_3_
	phi_bar_0_1_0_23_0_
	phi_bar_0_1_0_23_1_
	phi_bar_0_1_0_23_2_
	phi_bar_0_1_0_23_3_
	phi_bar_0_1_0_24_0_
	phi_bar_0_1_0_24_1_
	phi_bar_0_1_0_24_2_
	phi_bar_0_1_0_24_3_
	phi_bar_0_1_0_26_0_
	phi_bar_0_1_0_26_1_
	phi_bar_0_1_0_26_2_
	phi_bar_0_1_0_26_3_
	phi_bar_0_1_0_27_0_
	phi_bar_0_1_0_27_1_
	phi_bar_0_1_0_27_2_
	phi_bar_0_1_0_27_3_
	phi_bar_0_1_0_29_0_
	phi_bar_0_1_0_29_1_
	phi_bar_0_1_0_29_2_
	phi_bar_0_1_0_29_3_
	phi_bar_0_1_0_31_0_
	phi_bar_0_1_0_31_1_
	phi_bar_0_1_0_31_2_
	phi_bar_0_1_0_31_3_
	phi_bar_0_1_0_32_0_
	phi_bar_0_1_0_32_1_
	phi_bar_0_1_0_32_2_
	phi_bar_0_1_0_32_3_
	phi_bar_0_1_0_34_0_
	phi_bar_0_1_0_34_1_
	phi_bar_0_1_0_34_2_
	phi_bar_0_1_0_34_3_
	phi_bar_0_1_0_36_0_
	phi_bar_0_1_0_36_1_
	phi_bar_0_1_0_36_2_
	phi_bar_0_1_0_36_3_
	phi_bar_0_1_0_37_0_
	phi_bar_0_1_0_37_1_
	phi_bar_0_1_0_37_2_
	phi_bar_0_1_0_37_3_
	phi_bar_0_1_0_39_0_
	phi_bar_0_1_0_39_1_
	phi_bar_0_1_0_39_2_
	phi_bar_0_1_0_39_3_
	phi_bar_0_1_1_2_0_
	phi_bar_0_1_1_2_1_
	phi_bar_0_1_1_2_2_
	phi_bar_0_1_1_2_3_
	phi_bar_0_1_1_3_0_
	phi_bar_0_1_1_3_1_
	phi_bar_0_1_1_3_2_
	phi_bar_0_1_1_3_3_
	phi_bar_0_1_1_4_0_
	phi_bar_0_1_1_4_1_
	phi_bar_0_1_1_4_2_
	phi_bar_0_1_1_4_3_
	phi_bar_0_1_1_7_0_
	phi_bar_0_1_1_7_1_
	phi_bar_0_1_1_7_2_
	phi_bar_0_1_1_7_3_
	phi_bar_0_1_1_8_0_
	phi_bar_0_1_1_8_1_
	phi_bar_0_1_1_8_2_
	phi_bar_0_1_1_8_3_
	phi_bar_0_1_1_9_0_
	phi_bar_0_1_1_9_1_
	phi_bar_0_1_1_9_2_
	phi_bar_0_1_1_9_3_
	phi_bar_0_1_1_12_0_
	phi_bar_0_1_1_12_1_
	phi_bar_0_1_1_12_2_
	phi_bar_0_1_1_12_3_
	phi_bar_0_1_1_13_0_
	phi_bar_0_1_1_13_1_
	phi_bar_0_1_1_13_2_
	phi_bar_0_1_1_13_3_
	phi_bar_0_1_1_14_0_
	phi_bar_0_1_1_14_1_
	phi_bar_0_1_1_14_2_
	phi_bar_0_1_1_14_3_
	phi_bar_0_1_1_17_0_
	phi_bar_0_1_1_17_1_
	phi_bar_0_1_1_17_2_
	phi_bar_0_1_1_17_3_
	phi_bar_0_1_1_18_0_
	phi_bar_0_1_1_18_1_
	phi_bar_0_1_1_18_2_
	phi_bar_0_1_1_18_3_
	phi_bar_0_1_1_19_0_
	phi_bar_0_1_1_19_1_
	phi_bar_0_1_1_19_2_
	phi_bar_0_1_1_19_3_
	phi_bar_0_1_1_22_0_
	phi_bar_0_1_1_22_1_
	phi_bar_0_1_1_22_2_
	phi_bar_0_1_1_22_3_
	phi_bar_0_1_1_23_0_
	phi_bar_0_1_1_23_1_
	phi_bar_0_1_1_23_2_
	phi_bar_0_1_1_23_3_
	phi_bar_0_1_1_24_0_
	phi_bar_0_1_1_24_1_
	phi_bar_0_1_1_24_2_
	phi_bar_0_1_1_24_3_
	phi_bar_0_1_1_27_0_
	phi_bar_0_1_1_27_1_
	phi_bar_0_1_1_27_2_
	phi_bar_0_1_1_27_3_
	phi_bar_0_1_1_28_0_
	phi_bar_0_1_1_28_1_
	phi_bar_0_1_1_28_2_
	phi_bar_0_1_1_28_3_
	phi_bar_0_1_1_29_0_
	phi_bar_0_1_1_29_1_
	phi_bar_0_1_1_29_2_
	phi_bar_0_1_1_29_3_
	phi_bar_0_1_1_32_0_
	phi_bar_0_1_1_32_1_
	phi_bar_0_1_1_32_2_
	phi_bar_0_1_1_32_3_
	phi_bar_0_1_1_33_0_
	phi_bar_0_1_1_33_1_
	phi_bar_0_1_1_33_2_
	phi_bar_0_1_1_33_3_
	phi_bar_0_1_1_34_0_
	phi_bar_0_1_1_34_1_
	phi_bar_0_1_1_34_2_
	phi_bar_0_1_1_34_3_
	phi_bar_0_1_1_37_0_
	phi_bar_0_1_1_37_1_
	phi_bar_0_1_1_37_2_
	phi_bar_0_1_1_37_3_
	phi_bar_0_1_1_38_0_
	phi_bar_0_1_1_38_1_
	phi_bar_0_1_1_38_2_
	phi_bar_0_1_1_38_3_
	phi_bar_0_1_1_39_0_
	phi_bar_0_1_1_39_1_
	phi_bar_0_1_1_39_2_
	phi_bar_0_1_1_39_3_
	phi_bar_0_1_2_2_0_
	phi_bar_0_1_2_2_1_
	phi_bar_0_1_2_2_2_
	phi_bar_0_1_2_2_3_
	phi_bar_0_1_2_3_0_
	phi_bar_0_1_2_3_1_
	phi_bar_0_1_2_3_2_
	phi_bar_0_1_2_3_3_
	phi_bar_0_1_2_4_0_
	phi_bar_0_1_2_4_1_
	phi_bar_0_1_2_4_2_
	phi_bar_0_1_2_4_3_
	phi_bar_0_1_2_7_0_
	phi_bar_0_1_2_7_1_
	phi_bar_0_1_2_7_2_
	phi_bar_0_1_2_7_3_
	phi_bar_0_1_2_8_0_
	phi_bar_0_1_2_8_1_
	phi_bar_0_1_2_8_2_
	phi_bar_0_1_2_8_3_
	phi_bar_0_1_2_9_0_
	phi_bar_0_1_2_9_1_
	phi_bar_0_1_2_9_2_
	phi_bar_0_1_2_9_3_
	phi_bar_0_1_2_12_0_
	phi_bar_0_1_2_12_1_
	phi_bar_0_1_2_12_2_
	phi_bar_0_1_2_12_3_
	phi_bar_0_1_2_13_0_
	phi_bar_0_1_2_13_1_
	phi_bar_0_1_2_13_2_
	phi_bar_0_1_2_13_3_
	phi_bar_0_1_2_14_0_
	phi_bar_0_1_2_14_1_
	phi_bar_0_1_2_14_2_
	phi_bar_0_1_2_14_3_
	phi_bar_0_1_2_17_0_
	phi_bar_0_1_2_17_1_
	phi_bar_0_1_2_17_2_
	phi_bar_0_1_2_17_3_
	phi_bar_0_1_2_18_0_
	phi_bar_0_1_2_18_1_
	phi_bar_0_1_2_18_2_
	phi_bar_0_1_2_18_3_
	phi_bar_0_1_2_19_0_
	phi_bar_0_1_2_19_1_
	phi_bar_0_1_2_19_2_
	phi_bar_0_1_2_19_3_
	phi_bar_0_1_2_22_0_
	phi_bar_0_1_2_22_1_
	phi_bar_0_1_2_22_2_
	phi_bar_0_1_2_22_3_
	phi_bar_0_1_2_23_0_
	phi_bar_0_1_2_23_1_
	phi_bar_0_1_2_23_2_
	phi_bar_0_1_2_23_3_
	phi_bar_0_1_2_24_0_
	phi_bar_0_1_2_24_1_
	phi_bar_0_1_2_24_2_
	phi_bar_0_1_2_24_3_
	phi_bar_0_1_2_27_0_
	phi_bar_0_1_2_27_1_
	phi_bar_0_1_2_27_2_
	phi_bar_0_1_2_27_3_
	phi_bar_0_1_2_28_0_
	phi_bar_0_1_2_28_1_
	phi_bar_0_1_2_28_2_
	phi_bar_0_1_2_28_3_
	phi_bar_0_1_2_29_0_
	phi_bar_0_1_2_29_1_
	phi_bar_0_1_2_29_2_
	phi_bar_0_1_2_29_3_
	phi_bar_0_1_2_32_0_
	phi_bar_0_1_2_32_1_
	phi_bar_0_1_2_32_2_
	phi_bar_0_1_2_32_3_
	phi_bar_0_1_2_33_0_
	phi_bar_0_1_2_33_1_
	phi_bar_0_1_2_33_2_
	phi_bar_0_1_2_33_3_
	phi_bar_0_1_2_34_0_
	phi_bar_0_1_2_34_1_
	phi_bar_0_1_2_34_2_
	phi_bar_0_1_2_34_3_
	phi_bar_0_1_2_37_0_
	phi_bar_0_1_2_37_1_
	phi_bar_0_1_2_37_2_
	phi_bar_0_1_2_37_3_
	phi_bar_0_1_2_38_0_
	phi_bar_0_1_2_38_1_
	phi_bar_0_1_2_38_2_
	phi_bar_0_1_2_38_3_
	phi_bar_0_1_2_39_0_
	phi_bar_0_1_2_39_1_
	phi_bar_0_1_2_39_2_
	phi_bar_0_1_2_39_3_
	phi_bar_0_2_0_2_0_
	phi_bar_0_2_0_2_1_
	phi_bar_0_2_0_2_2_
	phi_bar_0_2_0_2_3_
	phi_bar_0_2_0_3_0_
	phi_bar_0_2_0_3_1_
	phi_bar_0_2_0_3_2_
	phi_bar_0_2_0_3_3_
	phi_bar_0_2_0_4_0_
	phi_bar_0_2_0_4_1_
	phi_bar_0_2_0_4_2_
	phi_bar_0_2_0_4_3_
	phi_bar_0_2_0_6_0_
	phi_bar_0_2_0_6_1_
	phi_bar_0_2_0_6_2_
	phi_bar_0_2_0_6_3_
	phi_bar_0_2_0_7_0_
	phi_bar_0_2_0_7_1_
	phi_bar_0_2_0_7_2_
	phi_bar_0_2_0_7_3_
	phi_bar_0_2_0_9_0_
	phi_bar_0_2_0_9_1_
	phi_bar_0_2_0_9_2_
	phi_bar_0_2_0_9_3_
	phi_bar_0_2_0_11_0_
	phi_bar_0_2_0_11_1_
	phi_bar_0_2_0_11_2_
	phi_bar_0_2_0_11_3_
	phi_bar_0_2_0_12_0_
	phi_bar_0_2_0_12_1_
	phi_bar_0_2_0_12_2_
	phi_bar_0_2_0_12_3_
	phi_bar_0_2_0_14_0_
	phi_bar_0_2_0_14_1_
	phi_bar_0_2_0_14_2_
	phi_bar_0_2_0_14_3_
	phi_bar_0_2_0_16_0_
	phi_bar_0_2_0_16_1_
	phi_bar_0_2_0_16_2_
	phi_bar_0_2_0_16_3_
	phi_bar_0_2_0_17_0_
	phi_bar_0_2_0_17_1_
	phi_bar_0_2_0_17_2_
	phi_bar_0_2_0_17_3_
	phi_bar_0_2_0_19_0_
	phi_bar_0_2_0_19_1_
	phi_bar_0_2_0_19_2_
	phi_bar_0_2_0_19_3_
	phi_bar_0_2_0_22_0_
	phi_bar_0_2_0_22_1_
	phi_bar_0_2_0_22_2_
	phi_bar_0_2_0_22_3_
	phi_bar_0_2_0_23_0_
	phi_bar_0_2_0_23_1_
	phi_bar_0_2_0_23_2_
	phi_bar_0_2_0_23_3_
	phi_bar_0_2_0_24_0_
	phi_bar_0_2_0_24_1_
	phi_bar_0_2_0_24_2_
	phi_bar_0_2_0_24_3_
	phi_bar_0_2_0_26_0_
	phi_bar_0_2_0_26_1_
	phi_bar_0_2_0_26_2_
	phi_bar_0_2_0_26_3_
	phi_bar_0_2_0_27_0_
	phi_bar_0_2_0_27_1_
	phi_bar_0_2_0_27_2_
	phi_bar_0_2_0_27_3_
	phi_bar_0_2_0_29_0_
	phi_bar_0_2_0_29_1_
	phi_bar_0_2_0_29_2_
	phi_bar_0_2_0_29_3_
	phi_bar_0_2_0_31_0_
	phi_bar_0_2_0_31_1_
	phi_bar_0_2_0_31_2_
	phi_bar_0_2_0_31_3_
	phi_bar_0_2_0_32_0_
	phi_bar_0_2_0_32_1_
	phi_bar_0_2_0_32_2_
	phi_bar_0_2_0_32_3_
	phi_bar_0_2_0_34_0_
	phi_bar_0_2_0_34_1_
	phi_bar_0_2_0_34_2_
	phi_bar_0_2_0_34_3_
	phi_bar_0_2_0_36_0_
	phi_bar_0_2_0_36_1_
	phi_bar_0_2_0_36_2_
	phi_bar_0_2_0_36_3_
	phi_bar_0_2_0_37_0_
	phi_bar_0_2_0_37_1_
	phi_bar_0_2_0_37_2_
	phi_bar_0_2_0_37_3_
	phi_bar_0_2_0_39_0_
	phi_bar_0_2_0_39_1_
	phi_bar_0_2_0_39_2_
	phi_bar_0_2_0_39_3_
	phi_bar_0_2_1_2_0_
	phi_bar_0_2_1_2_1_
	phi_bar_0_2_1_2_2_
	phi_bar_0_2_1_2_3_
	phi_bar_0_2_1_3_0_
	phi_bar_0_2_1_3_1_
	phi_bar_0_2_1_3_2_
	phi_bar_0_2_1_3_3_
	phi_bar_0_2_1_4_0_
	phi_bar_0_2_1_4_1_
	phi_bar_0_2_1_4_2_
	phi_bar_0_2_1_4_3_
	phi_bar_0_2_1_7_0_
	phi_bar_0_2_1_7_1_
	phi_bar_0_2_1_7_2_
	phi_bar_0_2_1_7_3_
	phi_bar_0_2_1_8_0_
	phi_bar_0_2_1_8_1_
	phi_bar_0_2_1_8_2_
	phi_bar_0_2_1_8_3_
	phi_bar_0_2_1_9_0_
	phi_bar_0_2_1_9_1_
	phi_bar_0_2_1_9_2_
	phi_bar_0_2_1_9_3_
	phi_bar_0_2_1_12_0_
	phi_bar_0_2_1_12_1_
	phi_bar_0_2_1_12_2_
	phi_bar_0_2_1_12_3_
	phi_bar_0_2_1_13_0_
	phi_bar_0_2_1_13_1_
	phi_bar_0_2_1_13_2_
	phi_bar_0_2_1_13_3_
	phi_bar_0_2_1_14_0_
	phi_bar_0_2_1_14_1_
	phi_bar_0_2_1_14_2_
	phi_bar_0_2_1_14_3_
	phi_bar_0_2_1_17_0_
	phi_bar_0_2_1_17_1_
	phi_bar_0_2_1_17_2_
	phi_bar_0_2_1_17_3_
	phi_bar_0_2_1_18_0_
	phi_bar_0_2_1_18_1_
	phi_bar_0_2_1_18_2_
	phi_bar_0_2_1_18_3_
	phi_bar_0_2_1_19_0_
	phi_bar_0_2_1_19_1_
	phi_bar_0_2_1_19_2_
	phi_bar_0_2_1_19_3_
	phi_bar_0_2_1_22_0_
	phi_bar_0_2_1_22_1_
	phi_bar_0_2_1_22_2_
	phi_bar_0_2_1_22_3_
	phi_bar_0_2_1_23_0_
	phi_bar_0_2_1_23_1_
	phi_bar_0_2_1_23_2_
	phi_bar_0_2_1_23_3_
	phi_bar_0_2_1_24_0_
	phi_bar_0_2_1_24_1_
	phi_bar_0_2_1_24_2_
	phi_bar_0_2_1_24_3_
	phi_bar_0_2_1_27_0_
	phi_bar_0_2_1_27_1_
	phi_bar_0_2_1_27_2_
	phi_bar_0_2_1_27_3_
	phi_bar_0_2_1_28_0_
	phi_bar_0_2_1_28_1_
	phi_bar_0_2_1_28_2_
	phi_bar_0_2_1_28_3_
	phi_bar_0_2_1_29_0_
	phi_bar_0_2_1_29_1_
	phi_bar_0_2_1_29_2_
	phi_bar_0_2_1_29_3_
	phi_bar_0_2_1_32_0_
	phi_bar_0_2_1_32_1_
	phi_bar_0_2_1_32_2_
	phi_bar_0_2_1_32_3_
	phi_bar_0_2_1_33_0_
	phi_bar_0_2_1_33_1_
	phi_bar_0_2_1_33_2_
	phi_bar_0_2_1_33_3_
	phi_bar_0_2_1_34_0_
	phi_bar_0_2_1_34_1_
	phi_bar_0_2_1_34_2_
	phi_bar_0_2_1_34_3_
	phi_bar_0_2_1_37_0_
	phi_bar_0_2_1_37_1_
	phi_bar_0_2_1_37_2_
	phi_bar_0_2_1_37_3_
	phi_bar_0_2_1_38_0_
	phi_bar_0_2_1_38_1_
	phi_bar_0_2_1_38_2_
	phi_bar_0_2_1_38_3_
	phi_bar_0_2_1_39_0_
	phi_bar_0_2_1_39_1_
	phi_bar_0_2_1_39_2_
	phi_bar_0_2_1_39_3_
	phi_bar_0_2_2_2_0_
	phi_bar_0_2_2_2_1_
	phi_bar_0_2_2_2_2_
	phi_bar_0_2_2_2_3_
	phi_bar_0_2_2_3_0_
	phi_bar_0_2_2_3_1_
	phi_bar_0_2_2_3_2_
	phi_bar_0_2_2_3_3_
	phi_bar_0_2_2_4_0_
	phi_bar_0_2_2_4_1_
	phi_bar_0_2_2_4_2_
	phi_bar_0_2_2_4_3_
	phi_bar_0_2_2_7_0_
	phi_bar_0_2_2_7_1_
	phi_bar_0_2_2_7_2_
	phi_bar_0_2_2_7_3_
	phi_bar_0_2_2_8_0_
	phi_bar_0_2_2_8_1_
	phi_bar_0_2_2_8_2_
	phi_bar_0_2_2_8_3_
	phi_bar_0_2_2_9_0_
	phi_bar_0_2_2_9_1_
	phi_bar_0_2_2_9_2_
	phi_bar_0_2_2_9_3_
	phi_bar_0_2_2_12_0_
	phi_bar_0_2_2_12_1_
	phi_bar_0_2_2_12_2_
	phi_bar_0_2_2_12_3_
	phi_bar_0_2_2_13_0_
	phi_bar_0_2_2_13_1_
	phi_bar_0_2_2_13_2_
	phi_bar_0_2_2_13_3_
	phi_bar_0_2_2_14_0_
	phi_bar_0_2_2_14_1_
	phi_bar_0_2_2_14_2_
	phi_bar_0_2_2_14_3_
	phi_bar_0_2_2_17_0_
	phi_bar_0_2_2_17_1_
	phi_bar_0_2_2_17_2_
	phi_bar_0_2_2_17_3_
	phi_bar_0_2_2_18_0_
	phi_bar_0_2_2_18_1_
	phi_bar_0_2_2_18_2_
	phi_bar_0_2_2_18_3_
	phi_bar_0_2_2_19_0_
	phi_bar_0_2_2_19_1_
	phi_bar_0_2_2_19_2_
	phi_bar_0_2_2_19_3_
	phi_bar_0_2_2_22_0_
	phi_bar_0_2_2_22_1_
	phi_bar_0_2_2_22_2_
	phi_bar_0_2_2_22_3_
	phi_bar_0_2_2_23_0_
	phi_bar_0_2_2_23_1_
	phi_bar_0_2_2_23_2_
	phi_bar_0_2_2_23_3_
	phi_bar_0_2_2_24_0_
	phi_bar_0_2_2_24_1_
	phi_bar_0_2_2_24_2_
	phi_bar_0_2_2_24_3_
	phi_bar_0_2_2_27_0_
	phi_bar_0_2_2_27_1_
	phi_bar_0_2_2_27_2_
	phi_bar_0_2_2_27_3_
	phi_bar_0_2_2_28_0_
	phi_bar_0_2_2_28_1_
	phi_bar_0_2_2_28_2_
	phi_bar_0_2_2_28_3_
	phi_bar_0_2_2_29_0_
	phi_bar_0_2_2_29_1_
	phi_bar_0_2_2_29_2_
	phi_bar_0_2_2_29_3_
	phi_bar_0_2_2_32_0_
	phi_bar_0_2_2_32_1_
	phi_bar_0_2_2_32_2_
	phi_bar_0_2_2_32_3_
	phi_bar_0_2_2_33_0_
	phi_bar_0_2_2_33_1_
	phi_bar_0_2_2_33_2_
	phi_bar_0_2_2_33_3_
	phi_bar_0_2_2_34_0_
	phi_bar_0_2_2_34_1_
	phi_bar_0_2_2_34_2_
	phi_bar_0_2_2_34_3_
	phi_bar_0_2_2_37_0_
	phi_bar_0_2_2_37_1_
	phi_bar_0_2_2_37_2_
	phi_bar_0_2_2_37_3_
	phi_bar_0_2_2_38_0_
	phi_bar_0_2_2_38_1_
	phi_bar_0_2_2_38_2_
	phi_bar_0_2_2_38_3_
	phi_bar_0_2_2_39_0_
	phi_bar_0_2_2_39_1_
	phi_bar_0_2_2_39_2_
	phi_bar_0_2_2_39_3_
	beta_0_1_0_2_
	omega_0_1_0_2_
	beta_0_1_0_3_
	omega_0_1_0_3_
	beta_0_1_0_4_
	omega_0_1_0_4_
	beta_0_1_0_6_
	omega_0_1_0_6_
	beta_0_1_0_7_
	omega_0_1_0_7_
	beta_0_1_0_9_
	omega_0_1_0_9_
	beta_0_1_0_11_
	omega_0_1_0_11_
	beta_0_1_0_12_
	omega_0_1_0_12_
	beta_0_1_0_14_
	omega_0_1_0_14_
	beta_0_1_0_16_
	omega_0_1_0_16_
	beta_0_1_0_17_
	omega_0_1_0_17_
	beta_0_1_0_19_
	omega_0_1_0_19_
	beta_0_1_0_22_
	omega_0_1_0_22_
	beta_0_1_0_23_
	omega_0_1_0_23_
	beta_0_1_0_24_
	omega_0_1_0_24_
	beta_0_1_0_26_
	omega_0_1_0_26_
	beta_0_1_0_27_
	omega_0_1_0_27_
	beta_0_1_0_29_
	omega_0_1_0_29_
	beta_0_1_0_31_
	omega_0_1_0_31_
	beta_0_1_0_32_
	omega_0_1_0_32_
	beta_0_1_0_34_
	omega_0_1_0_34_
	beta_0_1_0_36_
	omega_0_1_0_36_
	beta_0_1_0_37_
	omega_0_1_0_37_
	beta_0_1_0_39_
	omega_0_1_0_39_
	beta_0_1_1_2_
	omega_0_1_1_2_
	beta_0_1_1_3_
	omega_0_1_1_3_
	beta_0_1_1_4_
	omega_0_1_1_4_
	beta_0_1_1_7_
	omega_0_1_1_7_
	beta_0_1_1_8_
	omega_0_1_1_8_
	beta_0_1_1_9_
	omega_0_1_1_9_
	beta_0_1_1_12_
	omega_0_1_1_12_
	beta_0_1_1_13_
	omega_0_1_1_13_
	beta_0_1_1_14_
	omega_0_1_1_14_
	beta_0_1_1_17_
	omega_0_1_1_17_
	beta_0_1_1_18_
	omega_0_1_1_18_
	beta_0_1_1_19_
	omega_0_1_1_19_
	beta_0_1_1_22_
	omega_0_1_1_22_
	beta_0_1_1_23_
	omega_0_1_1_23_
	beta_0_1_1_24_
	omega_0_1_1_24_
	beta_0_1_1_27_
	omega_0_1_1_27_
	beta_0_1_1_28_
	omega_0_1_1_28_
	beta_0_1_1_29_
	omega_0_1_1_29_
	beta_0_1_1_32_
	omega_0_1_1_32_
	beta_0_1_1_33_
	omega_0_1_1_33_
	beta_0_1_1_34_
	omega_0_1_1_34_
	beta_0_1_1_37_
	omega_0_1_1_37_
	beta_0_1_1_38_
	omega_0_1_1_38_
	beta_0_1_1_39_
	omega_0_1_1_39_
	beta_0_1_2_2_
	omega_0_1_2_2_
	beta_0_1_2_3_
	omega_0_1_2_3_
	beta_0_1_2_4_
	omega_0_1_2_4_
	beta_0_1_2_7_
	omega_0_1_2_7_
	beta_0_1_2_8_
	omega_0_1_2_8_
	beta_0_1_2_9_
	omega_0_1_2_9_
	beta_0_1_2_12_
	omega_0_1_2_12_
	beta_0_1_2_13_
	omega_0_1_2_13_
	beta_0_1_2_14_
	omega_0_1_2_14_
	beta_0_1_2_17_
	omega_0_1_2_17_
	beta_0_1_2_18_
	omega_0_1_2_18_
	beta_0_1_2_19_
	omega_0_1_2_19_
	beta_0_1_2_22_
	omega_0_1_2_22_
	beta_0_1_2_23_
	omega_0_1_2_23_
	beta_0_1_2_24_
	omega_0_1_2_24_
	beta_0_1_2_27_
	omega_0_1_2_27_
	beta_0_1_2_28_
	omega_0_1_2_28_
	beta_0_1_2_29_
	omega_0_1_2_29_
	beta_0_1_2_32_
	omega_0_1_2_32_
	beta_0_1_2_33_
	omega_0_1_2_33_
	beta_0_1_2_34_
	omega_0_1_2_34_
	beta_0_1_2_37_
	omega_0_1_2_37_
	beta_0_1_2_38_
	omega_0_1_2_38_
	beta_0_1_2_39_
	omega_0_1_2_39_
	beta_0_2_0_2_
	omega_0_2_0_2_
	beta_0_2_0_3_
	omega_0_2_0_3_
	beta_0_2_0_4_
	omega_0_2_0_4_
	beta_0_2_0_6_
	omega_0_2_0_6_
	beta_0_2_0_7_
	omega_0_2_0_7_
	beta_0_2_0_9_
	omega_0_2_0_9_
	beta_0_2_0_11_
	omega_0_2_0_11_
	beta_0_2_0_12_
	omega_0_2_0_12_
	beta_0_2_0_14_
	omega_0_2_0_14_
	beta_0_2_0_16_
	omega_0_2_0_16_
	beta_0_2_0_17_
	omega_0_2_0_17_
	beta_0_2_0_19_
	omega_0_2_0_19_
	beta_0_2_0_22_
	omega_0_2_0_22_
	beta_0_2_0_23_
	omega_0_2_0_23_
	beta_0_2_0_24_
	omega_0_2_0_24_
	beta_0_2_0_26_
	omega_0_2_0_26_
	beta_0_2_0_27_
	omega_0_2_0_27_
	beta_0_2_0_29_
	omega_0_2_0_29_
	beta_0_2_0_31_
	omega_0_2_0_31_
	beta_0_2_0_32_
	omega_0_2_0_32_
	beta_0_2_0_34_
	omega_0_2_0_34_
	beta_0_2_0_36_
	omega_0_2_0_36_
	beta_0_2_0_37_
	omega_0_2_0_37_
	beta_0_2_0_39_
	omega_0_2_0_39_
	beta_0_2_1_2_
	omega_0_2_1_2_
	beta_0_2_1_3_
	omega_0_2_1_3_
	beta_0_2_1_4_
	omega_0_2_1_4_
	beta_0_2_1_7_
	omega_0_2_1_7_
	beta_0_2_1_8_
	omega_0_2_1_8_
	beta_0_2_1_9_
	omega_0_2_1_9_
	beta_0_2_1_12_
	omega_0_2_1_12_
	beta_0_2_1_13_
	omega_0_2_1_13_
	beta_0_2_1_14_
	omega_0_2_1_14_
	beta_0_2_1_17_
	omega_0_2_1_17_
	beta_0_2_1_18_
	omega_0_2_1_18_
	beta_0_2_1_19_
	omega_0_2_1_19_
	beta_0_2_1_22_
	omega_0_2_1_22_
	beta_0_2_1_23_
	omega_0_2_1_23_
	beta_0_2_1_24_
	omega_0_2_1_24_
	beta_0_2_1_27_
	omega_0_2_1_27_
	beta_0_2_1_28_
	omega_0_2_1_28_
	beta_0_2_1_29_
	omega_0_2_1_29_
	beta_0_2_1_32_
	omega_0_2_1_32_
	beta_0_2_1_33_
	omega_0_2_1_33_
	beta_0_2_1_34_
	omega_0_2_1_34_
	beta_0_2_1_37_
	omega_0_2_1_37_
	beta_0_2_1_38_
	omega_0_2_1_38_
	beta_0_2_1_39_
	omega_0_2_1_39_
	beta_0_2_2_2_
	omega_0_2_2_2_
	beta_0_2_2_3_
	omega_0_2_2_3_
	beta_0_2_2_4_
	omega_0_2_2_4_
	beta_0_2_2_7_
	omega_0_2_2_7_
	beta_0_2_2_8_
	omega_0_2_2_8_
	beta_0_2_2_9_
	omega_0_2_2_9_
	beta_0_2_2_12_
	omega_0_2_2_12_
	beta_0_2_2_13_
	omega_0_2_2_13_
	beta_0_2_2_14_
	omega_0_2_2_14_
	beta_0_2_2_17_
	omega_0_2_2_17_
	beta_0_2_2_18_
	omega_0_2_2_18_
	beta_0_2_2_19_
	omega_0_2_2_19_
	beta_0_2_2_22_
	omega_0_2_2_22_
	beta_0_2_2_23_
	omega_0_2_2_23_
	beta_0_2_2_24_
	omega_0_2_2_24_
	beta_0_2_2_27_
	omega_0_2_2_27_
	beta_0_2_2_28_
	omega_0_2_2_28_
	beta_0_2_2_29_
	omega_0_2_2_29_
	beta_0_2_2_32_
	omega_0_2_2_32_
	beta_0_2_2_33_
	omega_0_2_2_33_
	beta_0_2_2_34_
	omega_0_2_2_34_
	beta_0_2_2_37_
	omega_0_2_2_37_
	beta_0_2_2_38_
	omega_0_2_2_38_
	beta_0_2_2_39_
	omega_0_2_2_39_
	psi_bar_0_1_0_0_
	psi_bar_0_1_0_1_
	psi_bar_0_1_0_2_
	psi_bar_0_1_0_3_
	psi_bar_0_1_0_4_
	psi_bar_0_1_0_5_
	psi_bar_0_1_0_6_
	psi_bar_0_1_0_7_
	psi_bar_0_1_1_0_
	psi_bar_0_1_1_1_
	psi_bar_0_1_1_2_
	psi_bar_0_1_1_3_
	psi_bar_0_1_1_4_
	psi_bar_0_1_1_5_
	psi_bar_0_1_1_6_
	psi_bar_0_1_1_7_
	psi_bar_0_1_2_0_
	psi_bar_0_1_2_1_
	psi_bar_0_1_2_2_
	psi_bar_0_1_2_3_
	psi_bar_0_1_2_4_
	psi_bar_0_1_2_5_
	psi_bar_0_1_2_6_
	psi_bar_0_1_2_7_
	psi_bar_0_2_0_0_
	psi_bar_0_2_0_1_
	psi_bar_0_2_0_2_
	psi_bar_0_2_0_3_
	psi_bar_0_2_0_4_
	psi_bar_0_2_0_5_
	psi_bar_0_2_0_6_
	psi_bar_0_2_0_7_
	psi_bar_0_2_1_0_
	psi_bar_0_2_1_1_
	psi_bar_0_2_1_2_
	psi_bar_0_2_1_3_
	psi_bar_0_2_1_4_
	psi_bar_0_2_1_5_
	psi_bar_0_2_1_6_
	psi_bar_0_2_1_7_
	psi_bar_0_2_2_0_
	psi_bar_0_2_2_1_
	psi_bar_0_2_2_2_
	psi_bar_0_2_2_3_
	psi_bar_0_2_2_4_
	psi_bar_0_2_2_5_
	psi_bar_0_2_2_6_
	psi_bar_0_2_2_7_
	psi_0_1_0_
	psi_0_1_1_
	psi_0_1_2_
	psi_0_2_0_
	psi_0_2_1_
	psi_0_2_2_
	counts_0_1_0_
	counts_0_1_1_
	counts_0_1_2_
	counts_0_2_0_
	counts_0_2_1_
	counts_0_2_2_;

POSITIVE VARIABLES
	Sm_0_1_0_0_
	Sm_0_1_1_1_
	Sm_0_1_2_2_
	Sm_0_1_3_3_
	Sm_0_2_0_0_
	Sp_0_1_0_0_
	Sp_0_1_2_2_
	Sm_0_2_1_1_
	Sp_0_1_1_1_
	Sp_0_1_3_3_
	Sm_0_2_2_2_
	Sm_0_2_3_3_
	Sm_1_1_0_0_
	Sm_1_1_1_1_
	Sm_1_1_2_2_
	Sm_1_1_3_3_
	Sm_1_2_0_0_
	Sp_1_1_0_0_
	Sp_1_1_2_2_
	Sm_1_2_1_1_
	Sp_1_1_1_1_
	Sp_1_1_3_3_
	Sm_1_2_2_2_
	Sm_1_2_3_3_
	Sm_2_1_0_0_
	Sm_2_1_1_1_
	Sm_2_1_2_2_
	Sm_2_1_3_3_
	Sm_2_2_0_0_
	Sp_2_1_0_0_
	Sp_2_1_2_2_
	Sm_2_2_1_1_
	Sp_2_1_1_1_
	Sp_2_1_3_3_
	Sm_2_2_2_2_
	Sm_2_2_3_3_
	Ym_0_1_0_0_
	Ym_0_1_1_1_
	Ym_0_1_2_2_
	Ym_0_1_3_3_
	Ym_0_2_0_0_
	Ym_0_2_1_1_
	Ym_0_2_2_2_
	Ym_0_2_3_3_
	Ym_1_1_0_0_
	Ym_1_1_1_1_
	Ym_1_1_2_2_
	Ym_1_1_3_3_
	Ym_1_2_0_0_
	Ym_1_2_1_1_
	Ym_1_2_2_2_
	Ym_1_2_3_3_
	Ym_2_1_0_0_
	Ym_2_1_1_1_
	Ym_2_1_2_2_
	Ym_2_1_3_3_
	Ym_2_2_0_0_
	Ym_2_2_1_1_
	Ym_2_2_2_2_
	Ym_2_2_3_3_
	W_0_1_0_0_
	W_0_1_0_2_
	W_0_1_1_0_
	W_0_1_1_2_
	W_0_1_2_0_
	W_0_1_2_2_
	W_0_2_0_0_
	W_0_2_0_2_
	W_0_2_1_0_
	W_0_2_1_2_
	W_0_2_2_0_
	W_0_2_2_2_
	Sp_0_2_0_0_
	Sp_0_2_1_1_
	Sp_0_2_2_2_
	Sp_0_2_3_3_
	Sp_1_2_0_0_
	Sp_1_2_1_1_
	Sp_1_2_2_2_
	Sp_1_2_3_3_
	Sp_2_2_0_0_
	Sp_2_2_1_1_
	Sp_2_2_2_2_
	Sp_2_2_3_3_;

VARIABLES
	GAMS_OBJECTIVE
	x_0_0_
	y_0_0_
	theta_0_0_
	x_0_1_
	S_0_0_
	delta_0_0_
	x_0_2_
	S_0_1_
	delta_0_1_
	theta_0_1_
	y_0_1_
	y_0_2_
	theta_0_2_
	Sm_0_1_0_1_
	Sm_0_1_0_2_
	Sm_0_1_0_3_
	Sm_0_1_1_2_
	Sm_0_1_1_3_
	Sm_0_1_2_3_
	Sp_0_1_0_2_
	Sm_0_2_0_1_
	Sp_0_1_0_1_
	Sp_0_1_0_3_
	Sp_0_1_1_2_
	Sp_0_1_2_3_
	Sm_0_2_0_2_
	Sm_0_2_0_3_
	Sp_0_1_1_3_
	Sm_0_2_1_2_
	Sm_0_2_1_3_
	Sm_0_2_2_3_
	Sm_1_1_0_1_
	Sm_1_1_0_2_
	Sm_1_1_0_3_
	Sm_1_1_1_2_
	Sm_1_1_1_3_
	Sm_1_1_2_3_
	Sp_1_1_0_2_
	Sm_1_2_0_1_
	Sp_1_1_0_1_
	Sp_1_1_0_3_
	Sp_1_1_1_2_
	Sp_1_1_2_3_
	Sm_1_2_0_2_
	Sm_1_2_0_3_
	Sp_1_1_1_3_
	Sm_1_2_1_2_
	Sm_1_2_1_3_
	Sm_1_2_2_3_
	Sm_2_1_0_1_
	Sm_2_1_0_2_
	Sm_2_1_0_3_
	Sm_2_1_1_2_
	Sm_2_1_1_3_
	Sm_2_1_2_3_
	Sp_2_1_0_2_
	Sm_2_2_0_1_
	Sp_2_1_0_1_
	Sp_2_1_0_3_
	Sp_2_1_1_2_
	Sp_2_1_2_3_
	Sm_2_2_0_2_
	Sm_2_2_0_3_
	Sp_2_1_1_3_
	Sm_2_2_1_2_
	Sm_2_2_1_3_
	Sm_2_2_2_3_
	Ym_0_1_0_1_
	Ym_0_1_0_2_
	Ym_0_1_0_3_
	Ym_0_1_1_2_
	Ym_0_1_1_3_
	Ym_0_1_2_3_
	Ym_0_2_0_1_
	Ym_0_2_0_2_
	Ym_0_2_0_3_
	Ym_0_2_1_2_
	Ym_0_2_1_3_
	Ym_0_2_2_3_
	Ym_1_1_0_1_
	Ym_1_1_0_2_
	Ym_1_1_0_3_
	Ym_1_1_1_2_
	Ym_1_1_1_3_
	Ym_1_1_2_3_
	Ym_1_2_0_1_
	Ym_1_2_0_2_
	Ym_1_2_0_3_
	Ym_1_2_1_2_
	Ym_1_2_1_3_
	Ym_1_2_2_3_
	Ym_2_1_0_1_
	Ym_2_1_0_2_
	Ym_2_1_0_3_
	Ym_2_1_1_2_
	Ym_2_1_1_3_
	Ym_2_1_2_3_
	Ym_2_2_0_1_
	Ym_2_2_0_2_
	Ym_2_2_0_3_
	Ym_2_2_1_2_
	Ym_2_2_1_3_
	Ym_2_2_2_3_
	q_0_1_0_
	c2t_0_1_0_
	s2t_0_1_0_
	ecc_0_1_0_
	W_0_1_0_1_
	q_0_1_1_
	c2t_0_1_1_
	s2t_0_1_1_
	ecc_0_1_1_
	W_0_1_1_1_
	q_0_1_2_
	c2t_0_1_2_
	s2t_0_1_2_
	ecc_0_1_2_
	W_0_1_2_1_
	q_0_2_0_
	c2t_0_2_0_
	s2t_0_2_0_
	ecc_0_2_0_
	W_0_2_0_1_
	q_0_2_1_
	c2t_0_2_1_
	s2t_0_2_1_
	ecc_0_2_1_
	W_0_2_1_1_
	q_0_2_2_
	c2t_0_2_2_
	s2t_0_2_2_
	ecc_0_2_2_
	W_0_2_2_1_
	Sp_0_2_0_1_
	Sp_0_2_0_2_
	Sp_0_2_0_3_
	Sp_0_2_1_2_
	Sp_0_2_1_3_
	Sp_0_2_2_3_
	Sp_1_2_0_1_
	Sp_1_2_0_2_
	Sp_1_2_0_3_
	Sp_1_2_1_2_
	Sp_1_2_1_3_
	Sp_1_2_2_3_
	Sp_2_2_0_1_
	Sp_2_2_0_2_
	Sp_2_2_0_3_
	Sp_2_2_1_2_
	Sp_2_2_1_3_
	Sp_2_2_2_3_;


c02_1_.. x_0_0_ =e= 249.85303358623969 ;
c02_2_.. y_0_0_ =e= 43.6674043450676 ;
c02_3_.. theta_0_0_ =e= 0.081737382831709948 ;
c03_x_0_0_.. x_0_1_ - (x_0_0_ + S_0_0_*(1 + 0.5*delta_0_0_*(0.5*delta_0_0_)*((-0.16666666666666666) + 0.5*delta_0_0_*(0.5*delta_0_0_)*(0.008333333333333333 + 0.5*delta_0_0_*(0.5*delta_0_0_)*(-0.0001984126984126984))))*cos(theta_0_0_ + 0.5*delta_0_0_)) =e= 0 ;
c03_x_0_1_.. x_0_2_ - (x_0_1_ + S_0_1_*(1 + 0.5*delta_0_1_*(0.5*delta_0_1_)*((-0.16666666666666666) + 0.5*delta_0_1_*(0.5*delta_0_1_)*(0.008333333333333333 + 0.5*delta_0_1_*(0.5*delta_0_1_)*(-0.0001984126984126984))))*cos(theta_0_1_ + 0.5*delta_0_1_)) =e= 0 ;
c04_y_0_0_.. y_0_1_ - (y_0_0_ + S_0_0_*(1 + 0.5*delta_0_0_*(0.5*delta_0_0_)*((-0.16666666666666666) + 0.5*delta_0_0_*(0.5*delta_0_0_)*(0.008333333333333333 + 0.5*delta_0_0_*(0.5*delta_0_0_)*(-0.0001984126984126984))))*sin(theta_0_0_ + 0.5*delta_0_0_)) =e= 0 ;
c04_y_0_1_.. y_0_2_ - (y_0_1_ + S_0_1_*(1 + 0.5*delta_0_1_*(0.5*delta_0_1_)*((-0.16666666666666666) + 0.5*delta_0_1_*(0.5*delta_0_1_)*(0.008333333333333333 + 0.5*delta_0_1_*(0.5*delta_0_1_)*(-0.0001984126984126984))))*sin(theta_0_1_ + 0.5*delta_0_1_)) =e= 0 ;
c05_heading_0_0_.. theta_0_1_ - (theta_0_0_ + delta_0_0_) =e= 0 ;
c05_heading_0_1_.. theta_0_2_ - (theta_0_1_ + delta_0_1_) =e= 0 ;
c08_face_1__hi.. 0 - (0 - y_0_1_ + 130) =l= 0 ;
c08_face_2__hi.. 0 - (x_0_1_ + 0 + (-190)) =l= 0 ;
c08_face_3__hi.. (-284.33099565493239)*mu_0_1_2_ - (0 + y_0_1_ + (-290)) =l= 0 ;
c08_face_4__hi.. (-227.85143358623969)*mu_0_1_3_ - (-x_0_1_ + 0 + 60) =l= 0 ;
c08_face_5__hi.. (-50)*mu_0_1_4_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_6__hi.. 0 - (0 - y_0_1_ + 150) =l= 0 ;
c08_face_7__hi.. (-188.1453664137603)*mu_0_1_6_ - (x_0_1_ + 0 + (-400)) =l= 0 ;
c08_face_8__hi.. (-294.33099565493239)*mu_0_1_7_ - (0 + y_0_1_ + (-300)) =l= 0 ;
c08_face_9__hi.. (-27.851433586239693)*mu_0_1_8_ - (-x_0_1_ + 0 + 260) =l= 0 ;
c08_face_10__hi.. (-50)*mu_0_1_9_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_11__hi.. 0 - (0 - y_0_1_ + 120) =l= 0 ;
c08_face_12__hi.. (-358.1453664137603)*mu_0_1_11_ - (x_0_1_ + 0 + (-570)) =l= 0 ;
c08_face_13__hi.. (-284.33099565493239)*mu_0_1_12_ - (0 + y_0_1_ + (-290)) =l= 0 ;
c08_face_14__hi.. 0 - (-x_0_1_ + 0 + 470) =l= 0 ;
c08_face_15__hi.. (-50)*mu_0_1_14_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_16__hi.. 0 - (0 - y_0_1_ + 140) =l= 0 ;
c08_face_17__hi.. (-578.14536641376026)*mu_0_1_16_ - (x_0_1_ + 0 + (-790)) =l= 0 ;
c08_face_18__hi.. (-304.33099565493239)*mu_0_1_17_ - (0 + y_0_1_ + (-310)) =l= 0 ;
c08_face_19__hi.. 0 - (-x_0_1_ + 0 + 650) =l= 0 ;
c08_face_20__hi.. (-50)*mu_0_1_19_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_21__hi.. 0 - (0 - y_0_1_ + 430) =l= 0 ;
c08_face_22__hi.. 0 - (x_0_1_ + 0 + (-200)) =l= 0 ;
c08_face_23__hi.. (-594.33099565493239)*mu_0_1_22_ - (0 + y_0_1_ + (-600)) =l= 0 ;
c08_face_24__hi.. (-217.85143358623969)*mu_0_1_23_ - (-x_0_1_ + 0 + 70) =l= 0 ;
c08_face_25__hi.. (-50)*mu_0_1_24_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_26__hi.. 0 - (0 - y_0_1_ + 440) =l= 0 ;
c08_face_27__hi.. (-178.1453664137603)*mu_0_1_26_ - (x_0_1_ + 0 + (-390)) =l= 0 ;
c08_face_28__hi.. (-584.33099565493239)*mu_0_1_27_ - (0 + y_0_1_ + (-590)) =l= 0 ;
c08_face_29__hi.. (-17.851433586239693)*mu_0_1_28_ - (-x_0_1_ + 0 + 270) =l= 0 ;
c08_face_30__hi.. (-50)*mu_0_1_29_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_31__hi.. 0 - (0 - y_0_1_ + 450) =l= 0 ;
c08_face_32__hi.. (-348.1453664137603)*mu_0_1_31_ - (x_0_1_ + 0 + (-560)) =l= 0 ;
c08_face_33__hi.. (-604.33099565493239)*mu_0_1_32_ - (0 + y_0_1_ + (-610)) =l= 0 ;
c08_face_34__hi.. 0 - (-x_0_1_ + 0 + 460) =l= 0 ;
c08_face_35__hi.. (-50)*mu_0_1_34_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_36__hi.. 0 - (0 - y_0_1_ + 430) =l= 0 ;
c08_face_37__hi.. (-568.14536641376026)*mu_0_1_36_ - (x_0_1_ + 0 + (-780)) =l= 0 ;
c08_face_38__hi.. (-584.33099565493239)*mu_0_1_37_ - (0 + y_0_1_ + (-590)) =l= 0 ;
c08_face_39__hi.. 0 - (-x_0_1_ + 0 + 650) =l= 0 ;
c08_face_40__hi.. (-50)*mu_0_1_39_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_41__hi.. 0 - (0 - y_0_2_ + 130) =l= 0 ;
c08_face_42__hi.. (-16.143766413760318)*mu_0_2_1_ - (x_0_2_ + 0 + (-190)) =l= 0 ;
c08_face_43__hi.. (-322.3293956549324)*mu_0_2_2_ - (0 + y_0_2_ + (-290)) =l= 0 ;
c08_face_44__hi.. (-265.8498335862397)*mu_0_2_3_ - (-x_0_2_ + 0 + 60) =l= 0 ;
c08_face_45__hi.. (-50)*mu_0_2_4_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_46__hi.. 0 - (0 - y_0_2_ + 150) =l= 0 ;
c08_face_47__hi.. (-226.14376641376032)*mu_0_2_6_ - (x_0_2_ + 0 + (-400)) =l= 0 ;
c08_face_48__hi.. (-332.3293956549324)*mu_0_2_7_ - (0 + y_0_2_ + (-300)) =l= 0 ;
c08_face_49__hi.. (-65.84983358623969)*mu_0_2_8_ - (-x_0_2_ + 0 + 260) =l= 0 ;
c08_face_50__hi.. (-50)*mu_0_2_9_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_51__hi.. 0 - (0 - y_0_2_ + 120) =l= 0 ;
c08_face_52__hi.. (-396.1437664137603)*mu_0_2_11_ - (x_0_2_ + 0 + (-570)) =l= 0 ;
c08_face_53__hi.. (-322.3293956549324)*mu_0_2_12_ - (0 + y_0_2_ + (-290)) =l= 0 ;
c08_face_54__hi.. 0 - (-x_0_2_ + 0 + 470) =l= 0 ;
c08_face_55__hi.. (-50)*mu_0_2_14_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_56__hi.. 0 - (0 - y_0_2_ + 140) =l= 0 ;
c08_face_57__hi.. (-616.1437664137603)*mu_0_2_16_ - (x_0_2_ + 0 + (-790)) =l= 0 ;
c08_face_58__hi.. (-342.3293956549324)*mu_0_2_17_ - (0 + y_0_2_ + (-310)) =l= 0 ;
c08_face_59__hi.. 0 - (-x_0_2_ + 0 + 650) =l= 0 ;
c08_face_60__hi.. (-50)*mu_0_2_19_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_61__hi.. 0 - (0 - y_0_2_ + 430) =l= 0 ;
c08_face_62__hi.. (-26.143766413760318)*mu_0_2_21_ - (x_0_2_ + 0 + (-200)) =l= 0 ;
c08_face_63__hi.. (-632.3293956549323)*mu_0_2_22_ - (0 + y_0_2_ + (-600)) =l= 0 ;
c08_face_64__hi.. (-255.8498335862397)*mu_0_2_23_ - (-x_0_2_ + 0 + 70) =l= 0 ;
c08_face_65__hi.. (-50)*mu_0_2_24_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_66__hi.. 0 - (0 - y_0_2_ + 440) =l= 0 ;
c08_face_67__hi.. (-216.14376641376032)*mu_0_2_26_ - (x_0_2_ + 0 + (-390)) =l= 0 ;
c08_face_68__hi.. (-622.3293956549323)*mu_0_2_27_ - (0 + y_0_2_ + (-590)) =l= 0 ;
c08_face_69__hi.. (-55.849833586239697)*mu_0_2_28_ - (-x_0_2_ + 0 + 270) =l= 0 ;
c08_face_70__hi.. (-50)*mu_0_2_29_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_71__hi.. 0 - (0 - y_0_2_ + 450) =l= 0 ;
c08_face_72__hi.. (-386.1437664137603)*mu_0_2_31_ - (x_0_2_ + 0 + (-560)) =l= 0 ;
c08_face_73__hi.. (-642.3293956549323)*mu_0_2_32_ - (0 + y_0_2_ + (-610)) =l= 0 ;
c08_face_74__hi.. 0 - (-x_0_2_ + 0 + 460) =l= 0 ;
c08_face_75__hi.. (-50)*mu_0_2_34_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c08_face_76__hi.. 0 - (0 - y_0_2_ + 430) =l= 0 ;
c08_face_77__hi.. (-606.1437664137603)*mu_0_2_36_ - (x_0_2_ + 0 + (-780)) =l= 0 ;
c08_face_78__hi.. (-622.3293956549323)*mu_0_2_37_ - (0 + y_0_2_ + (-590)) =l= 0 ;
c08_face_79__hi.. 0 - (-x_0_2_ + 0 + 650) =l= 0 ;
c08_face_80__hi.. (-50)*mu_0_2_39_ - (0 + 0 + 100 + (-150)) =l= 0 ;
c09_outside_1__hi.. mu_0_1_0_ + mu_0_1_1_ + mu_0_1_2_ + mu_0_1_3_ + mu_0_1_4_ =l= 4 ;
c09_outside_2__hi.. mu_0_1_5_ + mu_0_1_6_ + mu_0_1_7_ + mu_0_1_8_ + mu_0_1_9_ =l= 4 ;
c09_outside_3__hi.. mu_0_1_10_ + mu_0_1_11_ + mu_0_1_12_ + mu_0_1_13_ + mu_0_1_14_ =l= 4 ;
c09_outside_4__hi.. mu_0_1_15_ + mu_0_1_16_ + mu_0_1_17_ + mu_0_1_18_ + mu_0_1_19_ =l= 4 ;
c09_outside_5__hi.. mu_0_1_20_ + mu_0_1_21_ + mu_0_1_22_ + mu_0_1_23_ + mu_0_1_24_ =l= 4 ;
c09_outside_6__hi.. mu_0_1_25_ + mu_0_1_26_ + mu_0_1_27_ + mu_0_1_28_ + mu_0_1_29_ =l= 4 ;
c09_outside_7__hi.. mu_0_1_30_ + mu_0_1_31_ + mu_0_1_32_ + mu_0_1_33_ + mu_0_1_34_ =l= 4 ;
c09_outside_8__hi.. mu_0_1_35_ + mu_0_1_36_ + mu_0_1_37_ + mu_0_1_38_ + mu_0_1_39_ =l= 4 ;
c09_outside_9__hi.. mu_0_2_0_ + mu_0_2_1_ + mu_0_2_2_ + mu_0_2_3_ + mu_0_2_4_ =l= 4 ;
c09_outside_10__hi.. mu_0_2_5_ + mu_0_2_6_ + mu_0_2_7_ + mu_0_2_8_ + mu_0_2_9_ =l= 4 ;
c09_outside_11__hi.. mu_0_2_10_ + mu_0_2_11_ + mu_0_2_12_ + mu_0_2_13_ + mu_0_2_14_ =l= 4 ;
c09_outside_12__hi.. mu_0_2_15_ + mu_0_2_16_ + mu_0_2_17_ + mu_0_2_18_ + mu_0_2_19_ =l= 4 ;
c09_outside_13__hi.. mu_0_2_20_ + mu_0_2_21_ + mu_0_2_22_ + mu_0_2_23_ + mu_0_2_24_ =l= 4 ;
c09_outside_14__hi.. mu_0_2_25_ + mu_0_2_26_ + mu_0_2_27_ + mu_0_2_28_ + mu_0_2_29_ =l= 4 ;
c09_outside_15__hi.. mu_0_2_30_ + mu_0_2_31_ + mu_0_2_32_ + mu_0_2_33_ + mu_0_2_34_ =l= 4 ;
c09_outside_16__hi.. mu_0_2_35_ + mu_0_2_36_ + mu_0_2_37_ + mu_0_2_38_ + mu_0_2_39_ =l= 4 ;
c15_1__hi.. - (1 - phi_bar_0_1_0_2_0_)*0 - (0 + 0 + 2939064.6633462925) =l= 0 ;
c15_2__hi.. - (1 - phi_bar_0_1_0_2_1_)*2142020.8559038565 - (33912.284577072605*x_0_1_ + 25645.316605850712*y_0_1_ + (-9471878.890321062)) =l= 0 ;
c15_3__hi.. - (1 - phi_bar_0_1_0_2_2_)*4074922.0835980354 - (0 + 19500*y_0_1_ + (-2939064.6633462925) + (-1246403.0049805616)) =l= 0 ;
c15_4__hi.. - (1 - phi_bar_0_1_0_2_3_)*2038086.0699262721 - ((-33912.284577072605)*x_0_1_ + (-6145.316605850712)*y_0_1_ + 8225475.8853405016) =l= 0 ;
c15_5__hi.. - (1 - phi_bar_0_1_0_3_0_)*0 - (0 + 0 + 2735500.4379574093) =l= 0 ;
c15_6__hi.. - (1 - phi_bar_0_1_0_3_1_)*1683281.4050374958 - (9912.284577072603*x_0_1_ + 25645.316605850712*y_0_1_ + (-3928628.2333849487)) =l= 0 ;
c15_7__hi.. - (1 - phi_bar_0_1_0_3_2_)*4100684.1870910483 - ((-24000)*x_0_1_ + 0 + (-2735500.4379574093) + 5543250.6569361137) =l= 0 ;
c15_8__hi.. - (1 - phi_bar_0_1_0_3_3_)*2384166.2496745307 - ((-33912.284577072605)*x_0_1_ + (-25645.316605850712)*y_0_1_ + 9471878.890321062) =l= 0 ;
c15_9__hi.. - (1 - phi_bar_0_1_0_4_0_)*1994922.0835980354 - (0 + 19500*y_0_1_ + (-859064.6633462922) + (-1246403.0049805616)) =l= 0 ;
c15_10__hi.. - (1 - phi_bar_0_1_0_4_1_)*2020684.1870910479 - ((-24000)*x_0_1_ + 0 + (-655500.4379574093) + 5543250.6569361137) =l= 0 ;
c15_11__hi.. - (1 - phi_bar_0_1_0_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2939064.6633462925 + 1246403.0049805616) =l= 0 ;
c15_12__hi.. - (1 - phi_bar_0_1_0_4_3_)*0 - (24000*x_0_1_ + 0 + 2735500.4379574093 + (-5543250.6569361137)) =l= 0 ;
c15_13__hi.. - (1 - phi_bar_0_1_0_6_0_)*0 - (0 + 0 + 2535468.3394149286) =l= 0 ;
c15_14__hi.. - (1 - phi_bar_0_1_0_6_1_)*1126862.8523546215 - (35412.284577072605*x_0_1_ + (-25354.683394149288)*y_0_1_ + (-6558508.8125842549)) =l= 0 ;
c15_15__hi.. - (1 - phi_bar_0_1_0_6_2_)*2965536.5746021429 - (22500*x_0_1_ + 0 + (-2535468.3394149286) + (-5196797.4908776069)) =l= 0 ;
c15_16__hi.. - (1 - phi_bar_0_1_0_6_3_)*2211372.4943479476 - ((-12912.284577072603)*x_0_1_ + 25354.683394149288*y_0_1_ + 1361711.321706648) =l= 0 ;
c15_17__hi.. - (1 - phi_bar_0_1_0_7_0_)*0 - (0 + 0 + 3305146.560526776) =l= 0 ;
c15_18__hi.. - (1 - phi_bar_0_1_0_7_1_)*754161.1203180374 - (35412.284577072605*x_0_1_ + (-4354.6833941492878)*y_0_1_ + (-7900788.971794091)) =l= 0 ;
c15_19__hi.. - (1 - phi_bar_0_1_0_7_2_)*4528377.6284901919 - (0 + 21000*y_0_1_ + (-3305146.560526776) + (-1342280.1592098356)) =l= 0 ;
c15_20__hi.. - (1 - phi_bar_0_1_0_7_3_)*3491232.2591607347 - ((-35412.284577072605)*x_0_1_ + 25354.683394149288*y_0_1_ + 6558508.8125842549) =l= 0 ;
c15_21__hi.. - (1 - phi_bar_0_1_0_9_0_)*2428377.6284901924 - (0 + 21000*y_0_1_ + (-1205146.5605267764) + (-1342280.1592098356)) =l= 0 ;
c15_22__hi.. - (1 - phi_bar_0_1_0_9_1_)*0 - ((-22500)*x_0_1_ + 0 + 2535468.3394149286 + 5196797.4908776069) =l= 0 ;
c15_23__hi.. - (1 - phi_bar_0_1_0_9_2_)*0 - (0 + (-21000)*y_0_1_ + 3305146.560526776 + 1342280.1592098356) =l= 0 ;
c15_24__hi.. - (1 - phi_bar_0_1_0_9_3_)*865536.5746021429 - (22500*x_0_1_ + 0 + (-435468.3394149288) + (-5196797.4908776069)) =l= 0 ;
c15_25__hi.. - (1 - phi_bar_0_1_0_11_0_)*0 - (0 + 0 + 5763530.784670252) =l= 0 ;
c15_26__hi.. - (1 - phi_bar_0_1_0_11_1_)*1550758.0255770399 - (33912.284577072605*x_0_1_ + (-50854.683394149288)*y_0_1_ + (-4582144.0246280907)) =l= 0 ;
c15_27__hi.. - (1 - phi_bar_0_1_0_11_2_)*6250941.4512157617 - (25500*x_0_1_ + 0 + (-5763530.784670252) + (-5889703.8229946215)) =l= 0 ;
c15_28__hi.. - (1 - phi_bar_0_1_0_11_3_)*3440752.552483824 - ((-8412.284577072603)*x_0_1_ + 50854.683394149288*y_0_1_ + (-1307559.7983665308)) =l= 0 ;
c15_29__hi.. - (1 - phi_bar_0_1_0_12_0_)*0 - (0 + 0 + 2260818.97180484) =l= 0 ;
c15_30__hi.. - (1 - phi_bar_0_1_0_12_1_)*1284542.5026937658 - (33912.284577072605*x_0_1_ + (-35854.683394149288)*y_0_1_ + (-5540915.5669208309)) =l= 0 ;
c15_31__hi.. - (1 - phi_bar_0_1_0_12_2_)*3134555.4489215659 - (0 + 15000*y_0_1_ + (-2260818.97180484) + (-958771.5422927397)) =l= 0 ;
c15_32__hi.. - (1 - phi_bar_0_1_0_12_3_)*4891260.285938314 - ((-33912.284577072605)*x_0_1_ + 50854.683394149288*y_0_1_ + 4582144.0246280907) =l= 0 ;
c15_33__hi.. - (1 - phi_bar_0_1_0_14_0_)*1434555.4489215659 - (0 + 15000*y_0_1_ + (-560818.9718048402) + (-958771.5422927397)) =l= 0 ;
c15_34__hi.. - (1 - phi_bar_0_1_0_14_1_)*0 - ((-25500)*x_0_1_ + 0 + 5763530.784670252 + 5889703.8229946215) =l= 0 ;
c15_35__hi.. - (1 - phi_bar_0_1_0_14_2_)*0 - (0 + (-15000)*y_0_1_ + 2260818.97180484 + 958771.5422927397) =l= 0 ;
c15_36__hi.. - (1 - phi_bar_0_1_0_14_3_)*4550941.4512157617 - (25500*x_0_1_ + 0 + (-4063530.7846702528) + (-5889703.8229946215)) =l= 0 ;
c15_37__hi.. - (1 - phi_bar_0_1_0_16_0_)*0 - (0 + 0 + 9503530.784670252) =l= 0 ;
c15_38__hi.. - (1 - phi_bar_0_1_0_16_1_)*2193774.6072785398 - (36912.284577072605*x_0_1_ + (-83854.68339414929)*y_0_1_ + (-3165752.9637010768)) =l= 0 ;
c15_39__hi.. - (1 - phi_bar_0_1_0_16_2_)*9990941.451215762 - (25500*x_0_1_ + 0 + (-9503530.784670252) + (-5889703.8229946215)) =l= 0 ;
c15_40__hi.. - (1 - phi_bar_0_1_0_16_3_)*5533620.770782325 - ((-11412.284577072603)*x_0_1_ + 83854.68339414929*y_0_1_ + (-2723950.8592935437)) =l= 0 ;
c15_41__hi.. - (1 - phi_bar_0_1_0_17_0_)*0 - (0 + 0 + 3445146.560526776) =l= 0 ;
c15_42__hi.. - (1 - phi_bar_0_1_0_17_1_)*1821072.8752419548 - (36912.284577072605*x_0_1_ + (-62854.683394149288)*y_0_1_ + (-4508033.122910912)) =l= 0 ;
c15_43__hi.. - (1 - phi_bar_0_1_0_17_2_)*4668377.6284901919 - (0 + 21000*y_0_1_ + (-3445146.560526776) + (-1342280.1592098356)) =l= 0 ;
c15_44__hi.. - (1 - phi_bar_0_1_0_17_3_)*6984128.504236817 - ((-36912.284577072605)*x_0_1_ + 83854.68339414929*y_0_1_ + 3165752.9637010768) =l= 0 ;
c15_45__hi.. - (1 - phi_bar_0_1_0_19_0_)*2288377.6284901924 - (0 + 21000*y_0_1_ + (-1065146.5605267764) + (-1342280.1592098356)) =l= 0 ;
c15_46__hi.. - (1 - phi_bar_0_1_0_19_1_)*0 - ((-25500)*x_0_1_ + 0 + 9503530.784670252 + 5889703.8229946215) =l= 0 ;
c15_47__hi.. - (1 - phi_bar_0_1_0_19_2_)*0 - (0 + (-21000)*y_0_1_ + 3445146.560526776 + 1342280.1592098356) =l= 0 ;
c15_48__hi.. - (1 - phi_bar_0_1_0_19_3_)*7610941.4512157617 - (25500*x_0_1_ + 0 + (-7123530.784670252) + (-5889703.8229946215)) =l= 0 ;
c15_49__hi.. - (1 - phi_bar_0_1_0_22_0_)*0 - (0 + 0 + 6969064.663346292) =l= 0 ;
c15_50__hi.. - (1 - phi_bar_0_1_0_22_1_)*2943454.8942457624 - (80412.284577072598*x_0_1_ + 24145.316605850712*y_0_1_ + (-20116049.88390551)) =l= 0 ;
c15_51__hi.. - (1 - phi_bar_0_1_0_22_2_)*8104922.083598035 - (0 + 19500*y_0_1_ + (-6969064.663346292) + (-1246403.0049805616)) =l= 0 ;
c15_52__hi.. - (1 - phi_bar_0_1_0_22_3_)*4656508.0315843709 - ((-80412.284577072598)*x_0_1_ + (-4645.316605850712)*y_0_1_ + 18869646.878924947) =l= 0 ;
c15_53__hi.. - (1 - phi_bar_0_1_0_23_0_)*0 - (0 + 0 + 2736469.215329747) =l= 0 ;
c15_54__hi.. - (1 - phi_bar_0_1_0_23_1_)*2456044.22770025 - (54912.284577072605*x_0_1_ + 24145.316605850712*y_0_1_ + (-14226346.060910888)) =l= 0 ;
c15_55__hi.. - (1 - phi_bar_0_1_0_23_2_)*4186976.948784238 - ((-25500)*x_0_1_ + 0 + (-2736469.215329747) + 5889703.8229946215) =l= 0 ;
c15_56__hi.. - (1 - phi_bar_0_1_0_23_3_)*5002588.2113326266 - ((-80412.284577072598)*x_0_1_ + (-24145.316605850712)*y_0_1_ + 20116049.88390551) =l= 0 ;
c15_57__hi.. - (1 - phi_bar_0_1_0_24_0_)*5894922.083598035 - (0 + 19500*y_0_1_ + (-4759064.663346292) + (-1246403.0049805616)) =l= 0 ;
c15_58__hi.. - (1 - phi_bar_0_1_0_24_1_)*1976976.9487842387 - ((-25500)*x_0_1_ + 0 + (-526469.2153297474) + 5889703.8229946215) =l= 0 ;
c15_59__hi.. - (1 - phi_bar_0_1_0_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6969064.663346292 + 1246403.0049805616) =l= 0 ;
c15_60__hi.. - (1 - phi_bar_0_1_0_24_3_)*0 - (25500*x_0_1_ + 0 + 2736469.215329747 + (-5889703.8229946215)) =l= 0 ;
c15_61__hi.. - (1 - phi_bar_0_1_0_26_0_)*0 - (0 + 0 + 2385468.3394149286) =l= 0 ;
c15_62__hi.. - (1 - phi_bar_0_1_0_26_1_)*1931706.5547615774 - (78912.284577072598*x_0_1_ + (-23854.683394149288)*y_0_1_ + (-16701527.782510236)) =l= 0 ;
c15_63__hi.. - (1 - phi_bar_0_1_0_26_2_)*2815536.5746021429 - (22500*x_0_1_ + 0 + (-2385468.3394149286) + (-5196797.4908776069)) =l= 0 ;
c15_64__hi.. - (1 - phi_bar_0_1_0_26_3_)*4598394.391940996 - ((-56412.284577072605)*x_0_1_ + 23854.683394149288*y_0_1_ + 11504730.291632628) =l= 0 ;
c15_65__hi.. - (1 - phi_bar_0_1_0_27_0_)*0 - (0 + 0 + 6312982.7661658088) =l= 0 ;
c15_66__hi.. - (1 - phi_bar_0_1_0_27_1_)*1612247.927301649 - (78912.284577072598*x_0_1_ + (-5854.6833941492878)*y_0_1_ + (-17852053.633261524)) =l= 0 ;
c15_67__hi.. - (1 - phi_bar_0_1_0_27_2_)*7361466.5387058789 - (0 + 18000*y_0_1_ + (-6312982.7661658088) + (-1150525.8507512875)) =l= 0 ;
c15_68__hi.. - (1 - phi_bar_0_1_0_27_3_)*5878254.156753782 - ((-78912.284577072598)*x_0_1_ + 23854.683394149288*y_0_1_ + 16701527.782510236) =l= 0 ;
c15_69__hi.. - (1 - phi_bar_0_1_0_29_0_)*5561466.5387058789 - (0 + 18000*y_0_1_ + (-4512982.7661658088) + (-1150525.8507512875)) =l= 0 ;
c15_70__hi.. - (1 - phi_bar_0_1_0_29_1_)*0 - ((-22500)*x_0_1_ + 0 + 2385468.3394149286 + 5196797.4908776069) =l= 0 ;
c15_71__hi.. - (1 - phi_bar_0_1_0_29_2_)*0 - (0 + (-18000)*y_0_1_ + 6312982.7661658088 + 1150525.8507512875) =l= 0 ;
c15_72__hi.. - (1 - phi_bar_0_1_0_29_3_)*1015536.5746021429 - (22500*x_0_1_ + 0 + (-585468.3394149288) + (-5196797.4908776069)) =l= 0 ;
c15_73__hi.. - (1 - phi_bar_0_1_0_31_0_)*0 - (0 + 0 + 5264499.56204259) =l= 0 ;
c15_74__hi.. - (1 - phi_bar_0_1_0_31_1_)*2441615.375021439 - (81912.284577072598*x_0_1_ + (-49354.683394149288)*y_0_1_ + (-15764522.492729593)) =l= 0 ;
c15_75__hi.. - (1 - phi_bar_0_1_0_31_2_)*5723239.01290895 - (24000*x_0_1_ + 0 + (-5264499.56204259) + (-5543250.6569361137)) =l= 0 ;
c15_76__hi.. - (1 - phi_bar_0_1_0_31_3_)*6169070.387360284 - ((-57912.284577072605)*x_0_1_ + 49354.683394149288*y_0_1_ + 10221271.835793477) =l= 0 ;
c15_77__hi.. - (1 - phi_bar_0_1_0_32_0_)*0 - (0 + 0 + 5460818.9718048405) =l= 0 ;
c15_78__hi.. - (1 - phi_bar_0_1_0_32_1_)*2175399.8521381635 - (81912.284577072598*x_0_1_ + (-34354.683394149288)*y_0_1_ + (-16723294.035022331)) =l= 0 ;
c15_79__hi.. - (1 - phi_bar_0_1_0_32_2_)*6334555.4489215668 - (0 + 15000*y_0_1_ + (-5460818.9718048405) + (-958771.5422927397)) =l= 0 ;
c15_80__hi.. - (1 - phi_bar_0_1_0_32_3_)*7534254.1364939176 - ((-81912.284577072598)*x_0_1_ + 49354.683394149288*y_0_1_ + 15764522.492729593) =l= 0 ;
c15_81__hi.. - (1 - phi_bar_0_1_0_34_0_)*4734555.4489215659 - (0 + 15000*y_0_1_ + (-3860818.97180484) + (-958771.5422927397)) =l= 0 ;
c15_82__hi.. - (1 - phi_bar_0_1_0_34_1_)*0 - ((-24000)*x_0_1_ + 0 + 5264499.56204259 + 5543250.6569361137) =l= 0 ;
c15_83__hi.. - (1 - phi_bar_0_1_0_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5460818.9718048405 + 958771.5422927397) =l= 0 ;
c15_84__hi.. - (1 - phi_bar_0_1_0_34_3_)*4123239.0129089523 - (24000*x_0_1_ + 0 + (-3664499.5620425907) + (-5543250.6569361137)) =l= 0 ;
c15_85__hi.. - (1 - phi_bar_0_1_0_36_0_)*0 - (0 + 0 + 8784499.56204259) =l= 0 ;
c15_86__hi.. - (1 - phi_bar_0_1_0_36_1_)*2969947.0940063484 - (78912.284577072598*x_0_1_ + (-82354.68339414929)*y_0_1_ + (-12962318.767568551)) =l= 0 ;
c15_87__hi.. - (1 - phi_bar_0_1_0_36_2_)*9243239.01290895 - (24000*x_0_1_ + 0 + (-8784499.56204259) + (-5543250.6569361137)) =l= 0 ;
c15_88__hi.. - (1 - phi_bar_0_1_0_36_3_)*7920642.6683753747 - ((-54912.284577072605)*x_0_1_ + 82354.68339414929*y_0_1_ + 7419068.110632436) =l= 0 ;
c15_89__hi.. - (1 - phi_bar_0_1_0_37_0_)*0 - (0 + 0 + 6839064.663346292) =l= 0 ;
c15_90__hi.. - (1 - phi_bar_0_1_0_37_1_)*2623866.9142580889 - (78912.284577072598*x_0_1_ + (-62854.683394149288)*y_0_1_ + (-14208721.772549111)) =l= 0 ;
c15_91__hi.. - (1 - phi_bar_0_1_0_37_2_)*7974922.083598035 - (0 + 19500*y_0_1_ + (-6839064.663346292) + (-1246403.0049805616)) =l= 0 ;
c15_92__hi.. - (1 - phi_bar_0_1_0_37_3_)*9285826.417509011 - ((-78912.284577072598)*x_0_1_ + 82354.68339414929*y_0_1_ + 12962318.767568551) =l= 0 ;
c15_93__hi.. - (1 - phi_bar_0_1_0_39_0_)*5894922.083598035 - (0 + 19500*y_0_1_ + (-4759064.663346292) + (-1246403.0049805616)) =l= 0 ;
c15_94__hi.. - (1 - phi_bar_0_1_0_39_1_)*0 - ((-24000)*x_0_1_ + 0 + 8784499.56204259 + 5543250.6569361137) =l= 0 ;
c15_95__hi.. - (1 - phi_bar_0_1_0_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6839064.663346292 + 1246403.0049805616) =l= 0 ;
c15_96__hi.. - (1 - phi_bar_0_1_0_39_3_)*7163239.01290895 - (24000*x_0_1_ + 0 + (-6704499.56204259) + (-5543250.6569361137)) =l= 0 ;
c15_97__hi.. - (1 - phi_bar_0_1_1_2_0_)*0 - (0 + 0 + 2417375.11336586) =l= 0 ;
c15_98__hi.. - (1 - phi_bar_0_1_1_2_1_)*29729389.44690262 - (27892.789769606083*x_0_1_ + 119455.9838220542*y_0_1_ + (-36315802.69457208)) =l= 0 ;
c15_99__hi.. - (1 - phi_bar_0_1_1_2_2_)*4335766.858588251 - (0 + 19500*y_0_1_ + (-2417375.11336586) + (-2028937.3299512092)) =l= 0 ;
c15_100__hi.. - (1 - phi_bar_0_1_1_2_3_)*0 - ((-27892.789769606083)*x_0_1_ + (-99955.9838220542)*y_0_1_ + 34286865.364620879) =l= 0 ;
c15_101__hi.. - (1 - phi_bar_0_1_1_3_0_)*0 - (0 + 0 + 12741971.607685782) =l= 0 ;
c15_102__hi.. - (1 - phi_bar_0_1_1_3_1_)*14260943.241443701 - (3892.7897696060827*x_0_1_ + 119455.9838220542*y_0_1_ + (-15762845.28304341)) =l= 0 ;
c15_103__hi.. - (1 - phi_bar_0_1_1_3_2_)*0 - ((-24000)*x_0_1_ + 0 + (-12741971.607685782) + 20552957.411528673) =l= 0 ;
c15_104__hi.. - (1 - phi_bar_0_1_1_3_3_)*0 - ((-27892.789769606083)*x_0_1_ + (-119455.9838220542)*y_0_1_ + 36315802.69457208) =l= 0 ;
c15_105__hi.. - (1 - phi_bar_0_1_1_4_0_)*2255766.8585882513 - (0 + 19500*y_0_1_ + (-337375.11336586048) + (-2028937.3299512092)) =l= 0 ;
c15_106__hi.. - (1 - phi_bar_0_1_1_4_1_)*0 - ((-24000)*x_0_1_ + 0 + (-10661971.607685782) + 20552957.411528673) =l= 0 ;
c15_107__hi.. - (1 - phi_bar_0_1_1_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2417375.11336586 + 2028937.3299512092) =l= 0 ;
c15_108__hi.. - (1 - phi_bar_0_1_1_4_3_)*2726474.5977731384 - (24000*x_0_1_ + 0 + 12741971.607685782 + (-20552957.411528673)) =l= 0 ;
c15_109__hi.. - (1 - phi_bar_0_1_1_7_0_)*0 - (0 + 0 + 2743327.045163234) =l= 0 ;
c15_110__hi.. - (1 - phi_bar_0_1_1_7_1_)*27744795.419017054 - (29392.789769606083*x_0_1_ + 89455.9838220542*y_0_1_ + (-34478920.486713849)) =l= 0 ;
c15_111__hi.. - (1 - phi_bar_0_1_1_7_2_)*4809287.386171963 - (0 + 21000*y_0_1_ + (-2743327.045163234) + (-2185009.4322551484)) =l= 0 ;
c15_112__hi.. - (1 - phi_bar_0_1_1_7_3_)*0 - ((-29392.789769606083)*x_0_1_ + (-68455.9838220542)*y_0_1_ + 32293911.0544587) =l= 0 ;
c15_113__hi.. - (1 - phi_bar_0_1_1_8_0_)*0 - (0 + 0 + 8945598.382205419) =l= 0 ;
c15_114__hi.. - (1 - phi_bar_0_1_1_8_1_)*13243127.101399314 - (6892.7897696060827*x_0_1_ + 89455.9838220542*y_0_1_ + (-15210522.913405715)) =l= 0 ;
c15_115__hi.. - (1 - phi_bar_0_1_1_8_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8945598.382205419) + 19268397.573308133) =l= 0 ;
c15_116__hi.. - (1 - phi_bar_0_1_1_8_3_)*0 - ((-29392.789769606083)*x_0_1_ + (-89455.9838220542)*y_0_1_ + 34478920.486713849) =l= 0 ;
c15_117__hi.. - (1 - phi_bar_0_1_1_9_0_)*2709287.386171963 - (0 + 21000*y_0_1_ + (-643327.04516323446) + (-2185009.4322551484)) =l= 0 ;
c15_118__hi.. - (1 - phi_bar_0_1_1_9_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6845598.38220542) + 19268397.573308133) =l= 0 ;
c15_119__hi.. - (1 - phi_bar_0_1_1_9_2_)*0 - (0 + (-21000)*y_0_1_ + 2743327.045163234 + 2185009.4322551484) =l= 0 ;
c15_120__hi.. - (1 - phi_bar_0_1_1_9_3_)*5556069.93541232 - (22500*x_0_1_ + 0 + 8945598.382205419 + (-19268397.573308133)) =l= 0 ;
c15_121__hi.. - (1 - phi_bar_0_1_1_12_0_)*0 - (0 + 0 + 1859519.317973739) =l= 0 ;
c15_122__hi.. - (1 - phi_bar_0_1_1_12_1_)*23679077.019662775 - (27892.789769606083*x_0_1_ + 57955.9838220542*y_0_1_ + (-29916846.50011058)) =l= 0 ;
c15_123__hi.. - (1 - phi_bar_0_1_1_12_2_)*3335205.2758371169 - (0 + 15000*y_0_1_ + (-1859519.317973739) + (-1560721.0230393917)) =l= 0 ;
c15_124__hi.. - (1 - phi_bar_0_1_1_12_3_)*0 - ((-27892.789769606083)*x_0_1_ + (-42955.9838220542)*y_0_1_ + 28356125.477071188) =l= 0 ;
c15_125__hi.. - (1 - phi_bar_0_1_1_13_0_)*0 - (0 + 0 + 6568344.8331661439) =l= 0 ;
c15_126__hi.. - (1 - phi_bar_0_1_1_13_1_)*7243852.9263626719 - (2392.7897696060827*x_0_1_ + 57955.9838220542*y_0_1_ + (-8079329.250361364)) =l= 0 ;
c15_127__hi.. - (1 - phi_bar_0_1_1_13_2_)*0 - ((-25500)*x_0_1_ + 0 + (-6568344.8331661439) + 21837517.249749213) =l= 0 ;
c15_128__hi.. - (1 - phi_bar_0_1_1_13_3_)*0 - ((-27892.789769606083)*x_0_1_ + (-57955.9838220542)*y_0_1_ + 29916846.50011058) =l= 0 ;
c15_129__hi.. - (1 - phi_bar_0_1_1_14_0_)*1635205.2758371166 - (0 + 15000*y_0_1_ + (-159519.31797373891) + (-1560721.0230393917)) =l= 0 ;
c15_130__hi.. - (1 - phi_bar_0_1_1_14_1_)*0 - ((-25500)*x_0_1_ + 0 + (-4868344.8331661439) + 21837517.249749213) =l= 0 ;
c15_131__hi.. - (1 - phi_bar_0_1_1_14_2_)*0 - (0 + (-15000)*y_0_1_ + 1859519.317973739 + 1560721.0230393917) =l= 0 ;
c15_132__hi.. - (1 - phi_bar_0_1_1_14_3_)*9866879.260133955 - (25500*x_0_1_ + 0 + 6568344.8331661439 + (-21837517.249749213)) =l= 0 ;
c15_133__hi.. - (1 - phi_bar_0_1_1_17_0_)*0 - (0 + 0 + 2883327.045163234) =l= 0 ;
c15_134__hi.. - (1 - phi_bar_0_1_1_17_1_)*22956398.071191058 - (30892.789769606083*x_0_1_ + 30955.9838220542*y_0_1_ + (-29676668.335080758)) =l= 0 ;
c15_135__hi.. - (1 - phi_bar_0_1_1_17_2_)*4949287.386171963 - (0 + 21000*y_0_1_ + (-2883327.045163234) + (-2185009.4322551484)) =l= 0 ;
c15_136__hi.. - (1 - phi_bar_0_1_1_17_3_)*0 - ((-30892.789769606083)*x_0_1_ + (-9955.9838220542)*y_0_1_ + 27491658.902825609) =l= 0 ;
c15_137__hi.. - (1 - phi_bar_0_1_1_18_0_)*0 - (0 + 0 + 3508344.8331661434) =l= 0 ;
c15_138__hi.. - (1 - phi_bar_0_1_1_18_1_)*6521173.977890956 - (5392.7897696060827*x_0_1_ + 30955.9838220542*y_0_1_ + (-7839151.085331542)) =l= 0 ;
c15_139__hi.. - (1 - phi_bar_0_1_1_18_2_)*0 - ((-25500)*x_0_1_ + 0 + (-3508344.8331661434) + 21837517.249749213) =l= 0 ;
c15_140__hi.. - (1 - phi_bar_0_1_1_18_3_)*0 - ((-30892.789769606083)*x_0_1_ + (-30955.9838220542)*y_0_1_ + 29676668.335080758) =l= 0 ;
c15_141__hi.. - (1 - phi_bar_0_1_1_19_0_)*2569287.386171963 - (0 + 21000*y_0_1_ + (-503327.04516323446) + (-2185009.4322551484)) =l= 0 ;
c15_142__hi.. - (1 - phi_bar_0_1_1_19_1_)*0 - ((-25500)*x_0_1_ + 0 + (-1128344.8331661434) + 21837517.249749213) =l= 0 ;
c15_143__hi.. - (1 - phi_bar_0_1_1_19_2_)*0 - (0 + (-21000)*y_0_1_ + 2883327.045163234 + 2185009.4322551484) =l= 0 ;
c15_144__hi.. - (1 - phi_bar_0_1_1_19_3_)*12926879.260133956 - (25500*x_0_1_ + 0 + 3508344.8331661434 + (-21837517.249749213)) =l= 0 ;
c15_145__hi.. - (1 - phi_bar_0_1_1_22_0_)*0 - (0 + 0 + 6447375.1133658607) =l= 0 ;
c15_146__hi.. - (1 - phi_bar_0_1_1_22_1_)*59551935.37419295 - (74392.78976960608*x_0_1_ + 117955.9838220542*y_0_1_ + (-75981085.57710495)) =l= 0 ;
c15_147__hi.. - (1 - phi_bar_0_1_1_22_2_)*8365766.858588252 - (0 + 19500*y_0_1_ + (-6447375.1133658607) + (-2028937.3299512092)) =l= 0 ;
c15_148__hi.. - (1 - phi_bar_0_1_1_22_3_)*0 - ((-74392.78976960608)*x_0_1_ + (-98455.9838220542)*y_0_1_ + 73952148.24715374) =l= 0 ;
c15_149__hi.. - (1 - phi_bar_0_1_1_23_0_)*0 - (0 + 0 + 13368344.833166143) =l= 0 ;
c15_150__hi.. - (1 - phi_bar_0_1_1_23_1_)*43116711.28089284 - (48892.78976960608*x_0_1_ + 117955.9838220542*y_0_1_ + (-54143568.327355735)) =l= 0 ;
c15_151__hi.. - (1 - phi_bar_0_1_1_23_2_)*0 - ((-25500)*x_0_1_ + 0 + (-13368344.833166143) + 21837517.249749213) =l= 0 ;
c15_152__hi.. - (1 - phi_bar_0_1_1_23_3_)*0 - ((-74392.78976960608)*x_0_1_ + (-117955.9838220542)*y_0_1_ + 75981085.57710495) =l= 0 ;
c15_153__hi.. - (1 - phi_bar_0_1_1_24_0_)*6155766.858588251 - (0 + 19500*y_0_1_ + (-4237375.1133658607) + (-2028937.3299512092)) =l= 0 ;
c15_154__hi.. - (1 - phi_bar_0_1_1_24_1_)*0 - ((-25500)*x_0_1_ + 0 + (-11158344.833166143) + 21837517.249749213) =l= 0 ;
c15_155__hi.. - (1 - phi_bar_0_1_1_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6447375.1133658607 + 2028937.3299512092) =l= 0 ;
c15_156__hi.. - (1 - phi_bar_0_1_1_24_3_)*3066879.2601339584 - (25500*x_0_1_ + 0 + 13368344.833166143 + (-21837517.249749213)) =l= 0 ;
c15_157__hi.. - (1 - phi_bar_0_1_1_27_0_)*0 - (0 + 0 + 5831423.1815684866) =l= 0 ;
c15_158__hi.. - (1 - phi_bar_0_1_1_27_1_)*55633785.570625 - (72892.78976960608*x_0_1_ + 87955.9838220542*y_0_1_ + (-71575083.692805618)) =l= 0 ;
c15_159__hi.. - (1 - phi_bar_0_1_1_27_2_)*7602246.3310045395 - (0 + 18000*y_0_1_ + (-5831423.1815684866) + (-1872865.22764727)) =l= 0 ;
c15_160__hi.. - (1 - phi_bar_0_1_1_27_3_)*0 - ((-72892.78976960608)*x_0_1_ + (-69955.9838220542)*y_0_1_ + 69702218.46515834) =l= 0 ;
c15_161__hi.. - (1 - phi_bar_0_1_1_28_0_)*0 - (0 + 0 + 8795598.382205419) =l= 0 ;
c15_162__hi.. - (1 - phi_bar_0_1_1_28_1_)*41132117.25300726 - (50392.78976960608*x_0_1_ + 87955.9838220542*y_0_1_ + (-52306686.11949749)) =l= 0 ;
c15_163__hi.. - (1 - phi_bar_0_1_1_28_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8795598.382205419) + 19268397.573308133) =l= 0 ;
c15_164__hi.. - (1 - phi_bar_0_1_1_28_3_)*0 - ((-72892.78976960608)*x_0_1_ + (-87955.9838220542)*y_0_1_ + 71575083.692805618) =l= 0 ;
c15_165__hi.. - (1 - phi_bar_0_1_1_29_0_)*5802246.3310045386 - (0 + 18000*y_0_1_ + (-4031423.181568486) + (-1872865.22764727)) =l= 0 ;
c15_166__hi.. - (1 - phi_bar_0_1_1_29_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6995598.38220542) + 19268397.573308133) =l= 0 ;
c15_167__hi.. - (1 - phi_bar_0_1_1_29_2_)*0 - (0 + (-18000)*y_0_1_ + 5831423.1815684866 + 1872865.22764727) =l= 0 ;
c15_168__hi.. - (1 - phi_bar_0_1_1_29_3_)*5706069.93541232 - (22500*x_0_1_ + 0 + 8795598.382205419 + (-19268397.573308133)) =l= 0 ;
c15_169__hi.. - (1 - phi_bar_0_1_1_32_0_)*0 - (0 + 0 + 5059519.3179737395) =l= 0 ;
c15_170__hi.. - (1 - phi_bar_0_1_1_32_1_)*54763538.026366964 - (75892.78976960608*x_0_1_ + 59455.9838220542*y_0_1_ + (-71178833.42547187)) =l= 0 ;
c15_171__hi.. - (1 - phi_bar_0_1_1_32_2_)*6535205.2758371178 - (0 + 15000*y_0_1_ + (-5059519.3179737395) + (-1560721.0230393917)) =l= 0 ;
c15_172__hi.. - (1 - phi_bar_0_1_1_32_3_)*0 - ((-75892.78976960608)*x_0_1_ + (-44455.9838220542)*y_0_1_ + 69618112.40243247) =l= 0 ;
c15_173__hi.. - (1 - phi_bar_0_1_1_33_0_)*0 - (0 + 0 + 6341971.607685782) =l= 0 ;
c15_174__hi.. - (1 - phi_bar_0_1_1_33_1_)*39295091.82090803 - (51892.78976960608*x_0_1_ + 59455.9838220542*y_0_1_ + (-50625876.013943188)) =l= 0 ;
c15_175__hi.. - (1 - phi_bar_0_1_1_33_2_)*0 - ((-24000)*x_0_1_ + 0 + (-6341971.607685782) + 20552957.411528673) =l= 0 ;
c15_176__hi.. - (1 - phi_bar_0_1_1_33_3_)*0 - ((-75892.78976960608)*x_0_1_ + (-59455.9838220542)*y_0_1_ + 71178833.42547187) =l= 0 ;
c15_177__hi.. - (1 - phi_bar_0_1_1_34_0_)*4935205.2758371169 - (0 + 15000*y_0_1_ + (-3459519.317973739) + (-1560721.0230393917)) =l= 0 ;
c15_178__hi.. - (1 - phi_bar_0_1_1_34_1_)*0 - ((-24000)*x_0_1_ + 0 + (-4741971.607685782) + 20552957.411528673) =l= 0 ;
c15_179__hi.. - (1 - phi_bar_0_1_1_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5059519.3179737395 + 1560721.0230393917) =l= 0 ;
c15_180__hi.. - (1 - phi_bar_0_1_1_34_3_)*9126474.597773138 - (24000*x_0_1_ + 0 + 6341971.607685782 + (-20552957.411528673)) =l= 0 ;
c15_181__hi.. - (1 - phi_bar_0_1_1_37_0_)*0 - (0 + 0 + 6317375.1133658607) =l= 0 ;
c15_182__hi.. - (1 - phi_bar_0_1_1_37_1_)*50026178.93074417 - (72892.78976960608*x_0_1_ + 30955.9838220542*y_0_1_ + (-65644343.805255935)) =l= 0 ;
c15_183__hi.. - (1 - phi_bar_0_1_1_37_2_)*8235766.858588251 - (0 + 19500*y_0_1_ + (-6317375.1133658607) + (-2028937.3299512092)) =l= 0 ;
c15_184__hi.. - (1 - phi_bar_0_1_1_37_3_)*0 - ((-72892.78976960608)*x_0_1_ + (-11455.9838220542)*y_0_1_ + 63615406.47530472) =l= 0 ;
c15_185__hi.. - (1 - phi_bar_0_1_1_38_0_)*0 - (0 + 0 + 3301971.607685782) =l= 0 ;
c15_186__hi.. - (1 - phi_bar_0_1_1_38_1_)*34557732.725285254 - (48892.78976960608*x_0_1_ + 30955.9838220542*y_0_1_ + (-45091386.393727265)) =l= 0 ;
c15_187__hi.. - (1 - phi_bar_0_1_1_38_2_)*0 - ((-24000)*x_0_1_ + 0 + (-3301971.607685782) + 20552957.411528673) =l= 0 ;
c15_188__hi.. - (1 - phi_bar_0_1_1_38_3_)*0 - ((-72892.78976960608)*x_0_1_ + (-30955.9838220542)*y_0_1_ + 65644343.805255935) =l= 0 ;
c15_189__hi.. - (1 - phi_bar_0_1_1_39_0_)*6155766.858588251 - (0 + 19500*y_0_1_ + (-4237375.1133658607) + (-2028937.3299512092)) =l= 0 ;
c15_190__hi.. - (1 - phi_bar_0_1_1_39_1_)*0 - ((-24000)*x_0_1_ + 0 + (-1221971.6076857818) + 20552957.411528673) =l= 0 ;
c15_191__hi.. - (1 - phi_bar_0_1_1_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6317375.1133658607 + 2028937.3299512092) =l= 0 ;
c15_192__hi.. - (1 - phi_bar_0_1_1_39_3_)*12166474.597773138 - (24000*x_0_1_ + 0 + 3301971.607685782 + (-20552957.411528673)) =l= 0 ;
c15_193__hi.. - (1 - phi_bar_0_1_2_2_0_)*0 - (0 + 0 + 2738149.7271228046) =l= 0 ;
c15_194__hi.. - (1 - phi_bar_0_1_2_2_1_)*27171795.456419069 - (31594.035312955439*x_0_1_ + 112437.6047667248*y_0_1_ + (-34502547.501127519)) =l= 0 ;
c15_195__hi.. - (1 - phi_bar_0_1_2_2_2_)*4175379.5517097786 - (0 + 19500*y_0_1_ + (-2738149.7271228046) + (-1547775.4093157928)) =l= 0 ;
c15_196__hi.. - (1 - phi_bar_0_1_2_2_3_)*0 - ((-31594.035312955439)*x_0_1_ + (-92937.6047667248)*y_0_1_ + 32954772.091811724) =l= 0 ;
c15_197__hi.. - (1 - phi_bar_0_1_2_3_0_)*0 - (0 + 0 + 11993344.508450646) =l= 0 ;
c15_198__hi.. - (1 - phi_bar_0_1_2_3_1_)*12826289.899812855 - (7594.0353129554387*x_0_1_ + 112437.6047667248*y_0_1_ + (-15072530.738451552)) =l= 0 ;
c15_199__hi.. - (1 - phi_bar_0_1_2_3_2_)*0 - ((-24000)*x_0_1_ + 0 + (-11993344.508450646) + 19430016.762675967) =l= 0 ;
c15_200__hi.. - (1 - phi_bar_0_1_2_3_3_)*0 - ((-31594.035312955439)*x_0_1_ + (-112437.6047667248)*y_0_1_ + 34502547.501127519) =l= 0 ;
c15_201__hi.. - (1 - phi_bar_0_1_2_4_0_)*2095379.551709779 - (0 + 19500*y_0_1_ + (-658149.7271228047) + (-1547775.4093157928)) =l= 0 ;
c15_202__hi.. - (1 - phi_bar_0_1_2_4_1_)*0 - ((-24000)*x_0_1_ + 0 + (-9913344.508450646) + 19430016.762675967) =l= 0 ;
c15_203__hi.. - (1 - phi_bar_0_1_2_4_2_)*0 - (0 + (-19500)*y_0_1_ + 2738149.7271228046 + 1547775.4093157928) =l= 0 ;
c15_204__hi.. - (1 - phi_bar_0_1_2_4_3_)*2352161.0481555685 - (24000*x_0_1_ + 0 + 11993344.508450646 + (-19430016.762675967)) =l= 0 ;
c15_205__hi.. - (1 - phi_bar_0_1_2_7_0_)*0 - (0 + 0 + 3088776.6292091743) =l= 0 ;
c15_206__hi.. - (1 - phi_bar_0_1_2_7_1_)*25857266.746650074 - (33094.03531295544*x_0_1_ + 82437.6047667248*y_0_1_ + (-33335730.611385856)) =l= 0 ;
c15_207__hi.. - (1 - phi_bar_0_1_2_7_2_)*4636562.5941489935 - (0 + 21000*y_0_1_ + (-3088776.6292091743) + (-1666835.0561862385)) =l= 0 ;
c15_208__hi.. - (1 - phi_bar_0_1_2_7_3_)*0 - ((-33094.03531295544)*x_0_1_ + (-61437.604766724806)*y_0_1_ + 31668895.555199616) =l= 0 ;
c15_209__hi.. - (1 - phi_bar_0_1_2_8_0_)*0 - (0 + 0 + 8243760.4766724808) =l= 0 ;
c15_210__hi.. - (1 - phi_bar_0_1_2_8_1_)*12408355.287331749 - (10594.035312955439*x_0_1_ + 82437.6047667248*y_0_1_ + (-15120089.896377135)) =l= 0 ;
c15_211__hi.. - (1 - phi_bar_0_1_2_8_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8243760.4766724808) + 18215640.71500872) =l= 0 ;
c15_212__hi.. - (1 - phi_bar_0_1_2_8_3_)*0 - ((-33094.03531295544)*x_0_1_ + (-82437.6047667248)*y_0_1_ + 33335730.611385856) =l= 0 ;
c15_213__hi.. - (1 - phi_bar_0_1_2_9_0_)*2536562.5941489935 - (0 + 21000*y_0_1_ + (-988776.6292091743) + (-1666835.0561862385)) =l= 0 ;
c15_214__hi.. - (1 - phi_bar_0_1_2_9_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6143760.4766724808) + 18215640.71500872) =l= 0 ;
c15_215__hi.. - (1 - phi_bar_0_1_2_9_2_)*0 - (0 + (-21000)*y_0_1_ + 3088776.6292091743 + 1666835.0561862385) =l= 0 ;
c15_216__hi.. - (1 - phi_bar_0_1_2_9_3_)*5205150.982645846 - (22500*x_0_1_ + 0 + 8243760.4766724808 + (-18215640.71500872)) =l= 0 ;
c15_217__hi.. - (1 - phi_bar_0_1_2_12_0_)*0 - (0 + 0 + 2106269.020863696) =l= 0 ;
c15_218__hi.. - (1 - phi_bar_0_1_2_12_1_)*22638993.701952457 - (31594.035312955439*x_0_1_ + 50937.604766724806*y_0_1_ + (-29621101.979439247)) =l= 0 ;
c15_219__hi.. - (1 - phi_bar_0_1_2_12_2_)*3211830.4243921377 - (0 + 15000*y_0_1_ + (-2106269.020863696) + (-1190596.468704456)) =l= 0 ;
c15_220__hi.. - (1 - phi_bar_0_1_2_12_3_)*0 - ((-31594.035312955439)*x_0_1_ + (-35937.604766724806)*y_0_1_ + 28430505.510734793) =l= 0 ;
c15_221__hi.. - (1 - phi_bar_0_1_2_13_0_)*0 - (0 + 0 + 5772928.540228811) =l= 0 ;
c15_222__hi.. - (1 - phi_bar_0_1_2_13_1_)*7396894.048058355 - (6094.0353129554387*x_0_1_ + 50937.604766724806*y_0_1_ + (-8976709.169096034)) =l= 0 ;
c15_223__hi.. - (1 - phi_bar_0_1_2_13_2_)*0 - ((-25500)*x_0_1_ + 0 + (-5772928.540228811) + 20644392.810343217) =l= 0 ;
c15_224__hi.. - (1 - phi_bar_0_1_2_13_3_)*0 - ((-31594.035312955439)*x_0_1_ + (-50937.604766724806)*y_0_1_ + 29621101.979439247) =l= 0 ;
c15_225__hi.. - (1 - phi_bar_0_1_2_14_0_)*1511830.4243921379 - (0 + 15000*y_0_1_ + (-406269.020863696) + (-1190596.468704456)) =l= 0 ;
c15_226__hi.. - (1 - phi_bar_0_1_2_14_1_)*0 - ((-25500)*x_0_1_ + 0 + (-4072928.5402288106) + 20644392.810343217) =l= 0 ;
c15_227__hi.. - (1 - phi_bar_0_1_2_14_2_)*0 - (0 + (-15000)*y_0_1_ + 2106269.020863696 + 1190596.468704456) =l= 0 ;
c15_228__hi.. - (1 - phi_bar_0_1_2_14_3_)*9469171.113665293 - (25500*x_0_1_ + 0 + 5772928.540228811 + (-20644392.810343217)) =l= 0 ;
c15_229__hi.. - (1 - phi_bar_0_1_2_17_0_)*0 - (0 + 0 + 3228776.6292091743) =l= 0 ;
c15_230__hi.. - (1 - phi_bar_0_1_2_17_1_)*22442171.370177038 - (34594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-29906780.431105725)) =l= 0 ;
c15_231__hi.. - (1 - phi_bar_0_1_2_17_2_)*4776562.5941489935 - (0 + 21000*y_0_1_ + (-3228776.6292091743) + (-1666835.0561862385)) =l= 0 ;
c15_232__hi.. - (1 - phi_bar_0_1_2_17_3_)*0 - ((-34594.03531295544)*x_0_1_ + (-2937.6047667248058)*y_0_1_ + 28239945.374919489) =l= 0 ;
c15_233__hi.. - (1 - phi_bar_0_1_2_18_0_)*0 - (0 + 0 + 2712928.5402288106) =l= 0 ;
c15_234__hi.. - (1 - phi_bar_0_1_2_18_1_)*7200071.716282934 - (9094.035312955438*x_0_1_ + 23937.604766724806*y_0_1_ + (-9262387.620762506)) =l= 0 ;
c15_235__hi.. - (1 - phi_bar_0_1_2_18_2_)*0 - ((-25500)*x_0_1_ + 0 + (-2712928.5402288106) + 20644392.810343217) =l= 0 ;
c15_236__hi.. - (1 - phi_bar_0_1_2_18_3_)*0 - ((-34594.03531295544)*x_0_1_ + (-23937.604766724806)*y_0_1_ + 29906780.431105725) =l= 0 ;
c15_237__hi.. - (1 - phi_bar_0_1_2_19_0_)*2396562.5941489935 - (0 + 21000*y_0_1_ + (-848776.6292091743) + (-1666835.0561862385)) =l= 0 ;
c15_238__hi.. - (1 - phi_bar_0_1_2_19_1_)*0 - ((-25500)*x_0_1_ + 0 + (-332928.54022881074) + 20644392.810343217) =l= 0 ;
c15_239__hi.. - (1 - phi_bar_0_1_2_19_2_)*0 - (0 + (-21000)*y_0_1_ + 3228776.6292091743 + 1666835.0561862385) =l= 0 ;
c15_240__hi.. - (1 - phi_bar_0_1_2_19_3_)*12529171.113665294 - (25500*x_0_1_ + 0 + 2712928.5402288106 + (-20644392.810343217)) =l= 0 ;
c15_241__hi.. - (1 - phi_bar_0_1_2_22_0_)*0 - (0 + 0 + 6768149.727122804) =l= 0 ;
c15_242__hi.. - (1 - phi_bar_0_1_2_22_1_)*54855656.331990778 - (78094.03531295544*x_0_1_ + 110937.6047667248*y_0_1_ + (-72029145.331941769)) =l= 0 ;
c15_243__hi.. - (1 - phi_bar_0_1_2_22_2_)*8205379.5517097786 - (0 + 19500*y_0_1_ + (-6768149.727122804) + (-1547775.4093157928)) =l= 0 ;
c15_244__hi.. - (1 - phi_bar_0_1_2_22_3_)*0 - ((-78094.03531295544)*x_0_1_ + (-91437.6047667248)*y_0_1_ + 70481369.92262597) =l= 0 ;
c15_245__hi.. - (1 - phi_bar_0_1_2_23_0_)*0 - (0 + 0 + 12572928.54022881) =l= 0 ;
c15_246__hi.. - (1 - phi_bar_0_1_2_23_1_)*39613556.678096659 - (52594.03531295544*x_0_1_ + 110937.6047667248*y_0_1_ + (-51384752.52159854)) =l= 0 ;
c15_247__hi.. - (1 - phi_bar_0_1_2_23_2_)*0 - ((-25500)*x_0_1_ + 0 + (-12572928.54022881) + 20644392.810343217) =l= 0 ;
c15_248__hi.. - (1 - phi_bar_0_1_2_23_3_)*0 - ((-78094.03531295544)*x_0_1_ + (-110937.6047667248)*y_0_1_ + 72029145.331941769) =l= 0 ;
c15_249__hi.. - (1 - phi_bar_0_1_2_24_0_)*5995379.5517097786 - (0 + 19500*y_0_1_ + (-4558149.727122804) + (-1547775.4093157928)) =l= 0 ;
c15_250__hi.. - (1 - phi_bar_0_1_2_24_1_)*0 - ((-25500)*x_0_1_ + 0 + (-10362928.54022881) + 20644392.810343217) =l= 0 ;
c15_251__hi.. - (1 - phi_bar_0_1_2_24_2_)*0 - (0 + (-19500)*y_0_1_ + 6768149.727122804 + 1547775.4093157928) =l= 0 ;
c15_252__hi.. - (1 - phi_bar_0_1_2_24_3_)*2669171.1136652948 - (25500*x_0_1_ + 0 + 12572928.54022881 + (-20644392.810343217)) =l= 0 ;
c15_253__hi.. - (1 - phi_bar_0_1_2_27_0_)*0 - (0 + 0 + 6127522.825036435) =l= 0 ;
c15_254__hi.. - (1 - phi_bar_0_1_2_27_1_)*51747939.427645989 - (76594.03531295544*x_0_1_ + 80937.6047667248*y_0_1_ + (-68433576.34686559)) =l= 0 ;
c15_255__hi.. - (1 - phi_bar_0_1_2_27_2_)*7454196.5092705656 - (0 + 18000*y_0_1_ + (-6127522.825036435) + (-1428715.7624453472)) =l= 0 ;
c15_256__hi.. - (1 - phi_bar_0_1_2_27_3_)*0 - ((-76594.03531295544)*x_0_1_ + (-62937.604766724806)*y_0_1_ + 67004860.584420256) =l= 0 ;
c15_257__hi.. - (1 - phi_bar_0_1_2_28_0_)*0 - (0 + 0 + 8093760.4766724808) =l= 0 ;
c15_258__hi.. - (1 - phi_bar_0_1_2_28_1_)*38299027.96832767 - (54094.03531295544*x_0_1_ + 80937.6047667248*y_0_1_ + (-50217935.63185688)) =l= 0 ;
c15_259__hi.. - (1 - phi_bar_0_1_2_28_2_)*0 - ((-22500)*x_0_1_ + 0 + (-8093760.4766724808) + 18215640.71500872) =l= 0 ;
c15_260__hi.. - (1 - phi_bar_0_1_2_28_3_)*0 - ((-76594.03531295544)*x_0_1_ + (-80937.6047667248)*y_0_1_ + 68433576.34686559) =l= 0 ;
c15_261__hi.. - (1 - phi_bar_0_1_2_29_0_)*5654196.5092705656 - (0 + 18000*y_0_1_ + (-4327522.825036435) + (-1428715.7624453472)) =l= 0 ;
c15_262__hi.. - (1 - phi_bar_0_1_2_29_1_)*0 - ((-22500)*x_0_1_ + 0 + (-6293760.4766724808) + 18215640.71500872) =l= 0 ;
c15_263__hi.. - (1 - phi_bar_0_1_2_29_2_)*0 - (0 + (-18000)*y_0_1_ + 6127522.825036435 + 1428715.7624453472) =l= 0 ;
c15_264__hi.. - (1 - phi_bar_0_1_2_29_3_)*5355150.982645846 - (22500*x_0_1_ + 0 + 8093760.4766724808 + (-18215640.71500872)) =l= 0 ;
c15_265__hi.. - (1 - phi_bar_0_1_2_32_0_)*0 - (0 + 0 + 5306269.020863696) =l= 0 ;
c15_266__hi.. - (1 - phi_bar_0_1_2_32_1_)*51440560.955517739 - (79594.03531295544*x_0_1_ + 52437.604766724806*y_0_1_ + (-68600195.15166163)) =l= 0 ;
c15_267__hi.. - (1 - phi_bar_0_1_2_32_2_)*6411830.4243921377 - (0 + 15000*y_0_1_ + (-5306269.020863696) + (-1190596.468704456)) =l= 0 ;
c15_268__hi.. - (1 - phi_bar_0_1_2_32_3_)*0 - ((-79594.03531295544)*x_0_1_ + (-37437.604766724806)*y_0_1_ + 67409598.68295717) =l= 0 ;
c15_269__hi.. - (1 - phi_bar_0_1_2_33_0_)*0 - (0 + 0 + 5593344.508450646) =l= 0 ;
c15_270__hi.. - (1 - phi_bar_0_1_2_33_1_)*37095055.39891152 - (55594.03531295544*x_0_1_ + 52437.604766724806*y_0_1_ + (-49170178.38898566)) =l= 0 ;
c15_271__hi.. - (1 - phi_bar_0_1_2_33_2_)*0 - ((-24000)*x_0_1_ + 0 + (-5593344.508450646) + 19430016.762675967) =l= 0 ;
c15_272__hi.. - (1 - phi_bar_0_1_2_33_3_)*0 - ((-79594.03531295544)*x_0_1_ + (-52437.604766724806)*y_0_1_ + 68600195.15166163) =l= 0 ;
c15_273__hi.. - (1 - phi_bar_0_1_2_34_0_)*4811830.4243921377 - (0 + 15000*y_0_1_ + (-3706269.020863696) + (-1190596.468704456)) =l= 0 ;
c15_274__hi.. - (1 - phi_bar_0_1_2_34_1_)*0 - ((-24000)*x_0_1_ + 0 + (-3993344.5084506455) + 19430016.762675967) =l= 0 ;
c15_275__hi.. - (1 - phi_bar_0_1_2_34_2_)*0 - (0 + (-15000)*y_0_1_ + 5306269.020863696 + 1190596.468704456) =l= 0 ;
c15_276__hi.. - (1 - phi_bar_0_1_2_34_3_)*8752161.048155568 - (24000*x_0_1_ + 0 + 5593344.508450646 + (-19430016.762675967)) =l= 0 ;
c15_277__hi.. - (1 - phi_bar_0_1_2_37_0_)*0 - (0 + 0 + 6638149.727122804) =l= 0 ;
c15_278__hi.. - (1 - phi_bar_0_1_2_37_1_)*47546806.094237916 - (76594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-63909309.765788667)) =l= 0 ;
c15_279__hi.. - (1 - phi_bar_0_1_2_37_2_)*8075379.5517097786 - (0 + 19500*y_0_1_ + (-6638149.727122804) + (-1547775.4093157928)) =l= 0 ;
c15_280__hi.. - (1 - phi_bar_0_1_2_37_3_)*0 - ((-76594.03531295544)*x_0_1_ + (-4437.6047667248058)*y_0_1_ + 62361534.35647288) =l= 0 ;
c15_281__hi.. - (1 - phi_bar_0_1_2_38_0_)*0 - (0 + 0 + 2553344.5084506455) =l= 0 ;
c15_282__hi.. - (1 - phi_bar_0_1_2_38_1_)*33201300.537631698 - (52594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-44479293.003112696)) =l= 0 ;
c15_283__hi.. - (1 - phi_bar_0_1_2_38_2_)*0 - ((-24000)*x_0_1_ + 0 + (-2553344.5084506455) + 19430016.762675967) =l= 0 ;
c15_284__hi.. - (1 - phi_bar_0_1_2_38_3_)*0 - ((-76594.03531295544)*x_0_1_ + (-23937.604766724806)*y_0_1_ + 63909309.765788667) =l= 0 ;
c15_285__hi.. - (1 - phi_bar_0_1_2_39_0_)*5995379.5517097786 - (0 + 19500*y_0_1_ + (-4558149.727122804) + (-1547775.4093157928)) =l= 0 ;
c15_286__hi.. - (1 - phi_bar_0_1_2_39_1_)*0 - ((-24000)*x_0_1_ + 0 + (-473344.50845064566) + 19430016.762675967) =l= 0 ;
c15_287__hi.. - (1 - phi_bar_0_1_2_39_2_)*0 - (0 + (-19500)*y_0_1_ + 6638149.727122804 + 1547775.4093157928) =l= 0 ;
c15_288__hi.. - (1 - phi_bar_0_1_2_39_3_)*11792161.048155569 - (24000*x_0_1_ + 0 + 2553344.5084506455 + (-19430016.762675967)) =l= 0 ;
c15_289__hi.. - (1 - phi_bar_0_2_0_2_0_)*0 - (0 + 0 + 2846186.7206468782) =l= 0 ;
c15_290__hi.. - (1 - phi_bar_0_2_0_2_1_)*4540160.305219824 - (32840.616007463977*x_0_2_ + 25685.740314373819*y_0_2_ + (-9419301.651616245)) =l= 0 ;
c15_291__hi.. - (1 - phi_bar_0_2_0_2_2_)*4862329.854947743 - (0 + 19500*y_0_2_ + (-2846186.7206468782) + (-1385719.9190296829)) =l= 0 ;
c15_292__hi.. - (1 - phi_bar_0_2_0_2_3_)*3407739.221319925 - ((-32840.616007463977)*x_0_2_ + (-6185.740314373819)*y_0_2_ + 8033581.7325865626) =l= 0 ;
c15_293__hi.. - (1 - phi_bar_0_2_0_3_0_)*0 - (0 + 0 + 2739812.300199874) =l= 0 ;
c15_294__hi.. - (1 - phi_bar_0_2_0_3_1_)*3162991.4609897663 - (8840.616007463979*x_0_2_ + 25685.740314373819*y_0_2_ + (-3869583.2013164349)) =l= 0 ;
c15_295__hi.. - (1 - phi_bar_0_2_0_3_2_)*5010489.855969816 - ((-24000)*x_0_2_ + 0 + (-2739812.300199874) + 5549718.4502998106) =l= 0 ;
c15_296__hi.. - (1 - phi_bar_0_2_0_3_3_)*4355471.287019059 - ((-32840.616007463977)*x_0_2_ + (-25685.740314373819)*y_0_2_ + 9419301.651616245) =l= 0 ;
c15_297__hi.. - (1 - phi_bar_0_2_0_4_0_)*2782329.854947743 - (0 + 19500*y_0_2_ + (-766186.7206468781) + (-1385719.9190296829)) =l= 0 ;
c15_298__hi.. - (1 - phi_bar_0_2_0_4_1_)*2930489.8559698155 - ((-24000)*x_0_2_ + 0 + (-659812.3001998742) + 5549718.4502998106) =l= 0 ;
c15_299__hi.. - (1 - phi_bar_0_2_0_4_2_)*0 - (0 + (-19500)*y_0_2_ + 2846186.7206468782 + 1385719.9190296829) =l= 0 ;
c15_300__hi.. - (1 - phi_bar_0_2_0_4_3_)*0 - (24000*x_0_2_ + 0 + 2739812.300199874 + (-5549718.4502998106)) =l= 0 ;
c15_301__hi.. - (1 - phi_bar_0_2_0_6_0_)*0 - (0 + 0 + 2531425.9685626179) =l= 0 ;
c15_302__hi.. - (1 - phi_bar_0_2_0_6_1_)*3200849.083073595 - (34340.616007463977*x_0_2_ + (-25314.25968562618)*y_0_2_ + (-6141968.4972977359)) =l= 0 ;
c15_303__hi.. - (1 - phi_bar_0_2_0_6_2_)*3822521.760028297 - (22500*x_0_2_ + 0 + (-2531425.9685626179) + (-5202861.047156072)) =l= 0 ;
c15_304__hi.. - (1 - phi_bar_0_2_0_6_3_)*3737550.0225373525 - ((-11840.616007463979)*x_0_2_ + 25314.25968562618*y_0_2_ + 939107.45014166366) =l= 0 ;
c15_305__hi.. - (1 - phi_bar_0_2_0_7_0_)*0 - (0 + 0 + 3205124.1606966383) =l= 0 ;
c15_306__hi.. - (1 - phi_bar_0_2_0_7_1_)*2180214.5507822186 - (34340.616007463977*x_0_2_ + (-4314.2596856261807)*y_0_2_ + (-7634282.2562527787)) =l= 0 ;
c15_307__hi.. - (1 - phi_bar_0_2_0_7_2_)*5376355.228405261 - (0 + 21000*y_0_2_ + (-3205124.1606966383) + (-1492313.758955043)) =l= 0 ;
c15_308__hi.. - (1 - phi_bar_0_2_0_7_3_)*5866310.231071673 - ((-34340.616007463977)*x_0_2_ + 25314.25968562618*y_0_2_ + 6141968.4972977359) =l= 0 ;
c15_309__hi.. - (1 - phi_bar_0_2_0_9_0_)*3276355.2284052614 - (0 + 21000*y_0_2_ + (-1105124.160696638) + (-1492313.758955043)) =l= 0 ;
c15_310__hi.. - (1 - phi_bar_0_2_0_9_1_)*0 - ((-22500)*x_0_2_ + 0 + 2531425.9685626179 + 5202861.047156072) =l= 0 ;
c15_311__hi.. - (1 - phi_bar_0_2_0_9_2_)*0 - (0 + (-21000)*y_0_2_ + 3205124.1606966383 + 1492313.758955043) =l= 0 ;
c15_312__hi.. - (1 - phi_bar_0_2_0_9_3_)*1722521.760028297 - (22500*x_0_2_ + 0 + (-431425.96856261807) + (-5202861.047156072)) =l= 0 ;
c15_313__hi.. - (1 - phi_bar_0_2_0_11_0_)*0 - (0 + 0 + 5758949.4310376346) =l= 0 ;
c15_314__hi.. - (1 - phi_bar_0_2_0_11_1_)*4354117.962377316 - (32840.616007463977*x_0_2_ + (-50814.25968562618)*y_0_2_ + (-3983015.8154228749)) =l= 0 ;
c15_315__hi.. - (1 - phi_bar_0_2_0_11_2_)*7222191.3280320708 - (25500*x_0_2_ + 0 + (-5758949.4310376346) + (-5896575.853443549)) =l= 0 ;
c15_316__hi.. - (1 - phi_bar_0_2_0_11_3_)*5948292.848762388 - ((-7340.616007463979)*x_0_2_ + 50814.25968562618*y_0_2_ + (-1913560.0380206741)) =l= 0 ;
c15_317__hi.. - (1 - phi_bar_0_2_0_12_0_)*0 - (0 + 0 + 2189374.4004975986) =l= 0 ;
c15_318__hi.. - (1 - phi_bar_0_2_0_12_1_)*3625093.2964549046 - (32840.616007463977*x_0_2_ + (-35814.25968562618)*y_0_2_ + (-5048954.214676477)) =l= 0 ;
c15_319__hi.. - (1 - phi_bar_0_2_0_12_2_)*3740253.7345751864 - (0 + 15000*y_0_2_ + (-2189374.4004975986) + (-1065938.3992536021)) =l= 0 ;
c15_320__hi.. - (1 - phi_bar_0_2_0_12_3_)*8360887.751767951 - ((-32840.616007463977)*x_0_2_ + 50814.25968562618*y_0_2_ + 3983015.8154228749) =l= 0 ;
c15_321__hi.. - (1 - phi_bar_0_2_0_14_0_)*2040253.7345751866 - (0 + 15000*y_0_2_ + (-489374.40049759863) + (-1065938.3992536021)) =l= 0 ;
c15_322__hi.. - (1 - phi_bar_0_2_0_14_1_)*0 - ((-25500)*x_0_2_ + 0 + 5758949.4310376346 + 5896575.853443549) =l= 0 ;
c15_323__hi.. - (1 - phi_bar_0_2_0_14_2_)*0 - (0 + (-15000)*y_0_2_ + 2189374.4004975986 + 1065938.3992536021) =l= 0 ;
c15_324__hi.. - (1 - phi_bar_0_2_0_14_3_)*5522191.3280320708 - (25500*x_0_2_ + 0 + (-4058949.431037634) + (-5896575.853443549)) =l= 0 ;
c15_325__hi.. - (1 - phi_bar_0_2_0_16_0_)*0 - (0 + 0 + 9498949.431037634) =l= 0 ;
c15_326__hi.. - (1 - phi_bar_0_2_0_16_1_)*6130118.3329353798 - (35840.616007463977*x_0_2_ + (-83814.25968562618)*y_0_2_ + (-2331666.1433524266)) =l= 0 ;
c15_327__hi.. - (1 - phi_bar_0_2_0_16_2_)*10962191.32803207 - (25500*x_0_2_ + 0 + (-9498949.431037634) + (-5896575.853443549)) =l= 0 ;
c15_328__hi.. - (1 - phi_bar_0_2_0_16_3_)*9644062.078204324 - ((-10340.616007463979)*x_0_2_ + 83814.25968562618*y_0_2_ + (-3564909.7100911224)) =l= 0 ;
c15_329__hi.. - (1 - phi_bar_0_2_0_17_0_)*0 - (0 + 0 + 3345124.1606966383) =l= 0 ;
c15_330__hi.. - (1 - phi_bar_0_2_0_17_1_)*5109483.8006440038 - (35840.616007463977*x_0_2_ + (-62814.25968562618)*y_0_2_ + (-3823979.9023074694)) =l= 0 ;
c15_331__hi.. - (1 - phi_bar_0_2_0_17_2_)*5516355.228405261 - (0 + 21000*y_0_2_ + (-3345124.1606966383) + (-1492313.758955043)) =l= 0 ;
c15_332__hi.. - (1 - phi_bar_0_2_0_17_3_)*12056656.981209885 - ((-35840.616007463977)*x_0_2_ + 83814.25968562618*y_0_2_ + 2331666.1433524266) =l= 0 ;
c15_333__hi.. - (1 - phi_bar_0_2_0_19_0_)*3136355.2284052614 - (0 + 21000*y_0_2_ + (-965124.1606966379) + (-1492313.758955043)) =l= 0 ;
c15_334__hi.. - (1 - phi_bar_0_2_0_19_1_)*0 - ((-25500)*x_0_2_ + 0 + 9498949.431037634 + 5896575.853443549) =l= 0 ;
c15_335__hi.. - (1 - phi_bar_0_2_0_19_2_)*0 - (0 + (-21000)*y_0_2_ + 3345124.1606966383 + 1492313.758955043) =l= 0 ;
c15_336__hi.. - (1 - phi_bar_0_2_0_19_3_)*8582191.32803207 - (25500*x_0_2_ + 0 + (-7118949.4310376346) + (-5896575.853443549)) =l= 0 ;
c15_337__hi.. - (1 - phi_bar_0_2_0_22_0_)*0 - (0 + 0 + 6876186.7206468787) =l= 0 ;
c15_338__hi.. - (1 - phi_bar_0_2_0_22_1_)*7053337.007507801 - (79340.616007463977*x_0_2_ + 24185.740314373819*y_0_2_ + (-20065287.309146766)) =l= 0 ;
c15_339__hi.. - (1 - phi_bar_0_2_0_22_2_)*8892329.8549477439 - (0 + 19500*y_0_2_ + (-6876186.7206468787) + (-1385719.9190296829)) =l= 0 ;
c15_340__hi.. - (1 - phi_bar_0_2_0_22_3_)*7734274.5190319456 - ((-79340.616007463977)*x_0_2_ + (-4685.740314373819)*y_0_2_ + 18679567.390117086) =l= 0 ;
c15_341__hi.. - (1 - phi_bar_0_2_0_23_0_)*0 - (0 + 0 + 2741050.5689623659) =l= 0 ;
c15_342__hi.. - (1 - phi_bar_0_2_0_23_1_)*5590095.1105133668 - (53840.616007463977*x_0_2_ + 24185.740314373819*y_0_2_ + (-14168711.455703219)) =l= 0 ;
c15_343__hi.. - (1 - phi_bar_0_2_0_23_2_)*5153645.47196793 - ((-25500)*x_0_2_ + 0 + (-2741050.5689623659) + 5896575.853443549) =l= 0 ;
c15_344__hi.. - (1 - phi_bar_0_2_0_23_3_)*8682006.584731087 - ((-79340.616007463977)*x_0_2_ + (-24185.740314373819)*y_0_2_ + 20065287.309146766) =l= 0 ;
c15_345__hi.. - (1 - phi_bar_0_2_0_24_0_)*6682329.854947743 - (0 + 19500*y_0_2_ + (-4666186.7206468787) + (-1385719.9190296829)) =l= 0 ;
c15_346__hi.. - (1 - phi_bar_0_2_0_24_1_)*2943645.471967929 - ((-25500)*x_0_2_ + 0 + (-531050.5689623656) + 5896575.853443549) =l= 0 ;
c15_347__hi.. - (1 - phi_bar_0_2_0_24_2_)*0 - (0 + (-19500)*y_0_2_ + 6876186.7206468787 + 1385719.9190296829) =l= 0 ;
c15_348__hi.. - (1 - phi_bar_0_2_0_24_3_)*0 - (25500*x_0_2_ + 0 + 2741050.5689623659 + (-5896575.853443549)) =l= 0 ;
c15_349__hi.. - (1 - phi_bar_0_2_0_26_0_)*0 - (0 + 0 + 2381425.9685626179) =l= 0 ;
c15_350__hi.. - (1 - phi_bar_0_2_0_26_1_)*5624065.146648334 - (77840.616007463977*x_0_2_ + (-23814.25968562618)*y_0_2_ + (-16307427.028391503)) =l= 0 ;
c15_351__hi.. - (1 - phi_bar_0_2_0_26_2_)*3672521.760028297 - (22500*x_0_2_ + 0 + (-2381425.9685626179) + (-5202861.047156072)) =l= 0 ;
c15_352__hi.. - (1 - phi_bar_0_2_0_26_3_)*7698065.158962613 - ((-55340.616007463977)*x_0_2_ + 23814.25968562618*y_0_2_ + 11104565.981235432) =l= 0 ;
c15_353__hi.. - (1 - phi_bar_0_2_0_27_0_)*0 - (0 + 0 + 6227249.2805971187) =l= 0 ;
c15_354__hi.. - (1 - phi_bar_0_2_0_27_1_)*4749235.547541441 - (77840.616007463977*x_0_2_ + (-5814.2596856261807)*y_0_2_ + (-17586553.107495826)) =l= 0 ;
c15_355__hi.. - (1 - phi_bar_0_2_0_27_2_)*8088304.4814902246 - (0 + 18000*y_0_2_ + (-6227249.2805971187) + (-1279126.0791043225)) =l= 0 ;
c15_356__hi.. - (1 - phi_bar_0_2_0_27_3_)*9826825.367496933 - ((-77840.616007463977)*x_0_2_ + 23814.25968562618*y_0_2_ + 16307427.028391503) =l= 0 ;
c15_357__hi.. - (1 - phi_bar_0_2_0_29_0_)*6288304.4814902246 - (0 + 18000*y_0_2_ + (-4427249.2805971187) + (-1279126.0791043225)) =l= 0 ;
c15_358__hi.. - (1 - phi_bar_0_2_0_29_1_)*0 - ((-22500)*x_0_2_ + 0 + 2381425.9685626179 + 5202861.047156072) =l= 0 ;
c15_359__hi.. - (1 - phi_bar_0_2_0_29_2_)*0 - (0 + (-18000)*y_0_2_ + 6227249.2805971187 + 1279126.0791043225) =l= 0 ;
c15_360__hi.. - (1 - phi_bar_0_2_0_29_3_)*1872521.760028297 - (22500*x_0_2_ + 0 + (-581425.9685626181) + (-5202861.047156072)) =l= 0 ;
c15_361__hi.. - (1 - phi_bar_0_2_0_31_0_)*0 - (0 + 0 + 5260187.699800126) =l= 0 ;
c15_362__hi.. - (1 - phi_bar_0_2_0_31_1_)*7035553.184245194 - (80840.616007463977*x_0_2_ + (-49314.25968562618)*y_0_2_ + (-15189046.555947859)) =l= 0 ;
c15_363__hi.. - (1 - phi_bar_0_2_0_31_2_)*6637356.5440301839 - (24000*x_0_2_ + 0 + (-5260187.699800126) + (-5549718.4502998106)) =l= 0 ;
c15_364__hi.. - (1 - phi_bar_0_2_0_31_3_)*10476477.374130134 - ((-56840.616007463977)*x_0_2_ + 49314.25968562618*y_0_2_ + 9639328.105648044) =l= 0 ;
c15_365__hi.. - (1 - phi_bar_0_2_0_32_0_)*0 - (0 + 0 + 5389374.4004975986) =l= 0 ;
c15_366__hi.. - (1 - phi_bar_0_2_0_32_1_)*6306528.5183227826 - (80840.616007463977*x_0_2_ + (-34314.25968562618)*y_0_2_ + (-16254984.95520146)) =l= 0 ;
c15_367__hi.. - (1 - phi_bar_0_2_0_32_2_)*6940253.7345751869 - (0 + 15000*y_0_2_ + (-5389374.4004975986) + (-1065938.3992536021)) =l= 0 ;
c15_368__hi.. - (1 - phi_bar_0_2_0_32_3_)*12747154.929900073 - ((-80840.616007463977)*x_0_2_ + 49314.25968562618*y_0_2_ + 15189046.555947859) =l= 0 ;
c15_369__hi.. - (1 - phi_bar_0_2_0_34_0_)*5340253.7345751878 - (0 + 15000*y_0_2_ + (-3789374.400497599) + (-1065938.3992536021)) =l= 0 ;
c15_370__hi.. - (1 - phi_bar_0_2_0_34_1_)*0 - ((-24000)*x_0_2_ + 0 + 5260187.699800126 + 5549718.4502998106) =l= 0 ;
c15_371__hi.. - (1 - phi_bar_0_2_0_34_2_)*0 - (0 + (-15000)*y_0_2_ + 5389374.4004975986 + 1065938.3992536021) =l= 0 ;
c15_372__hi.. - (1 - phi_bar_0_2_0_34_3_)*5037356.5440301839 - (24000*x_0_2_ + 0 + (-3660187.6998001258) + (-5549718.4502998106)) =l= 0 ;
c15_373__hi.. - (1 - phi_bar_0_2_0_36_0_)*0 - (0 + 0 + 8780187.699800126) =l= 0 ;
c15_374__hi.. - (1 - phi_bar_0_2_0_36_1_)*8467261.34374574 - (77840.616007463977*x_0_2_ + (-82314.25968562618)*y_0_2_ + (-12150267.271302454)) =l= 0 ;
c15_375__hi.. - (1 - phi_bar_0_2_0_36_2_)*10157356.544030184 - (24000*x_0_2_ + 0 + (-8780187.699800126) + (-5549718.4502998106)) =l= 0 ;
c15_376__hi.. - (1 - phi_bar_0_2_0_36_3_)*13604577.214629587 - ((-53840.616007463977)*x_0_2_ + 82314.25968562618*y_0_2_ + 6600548.8210026445) =l= 0 ;
c15_377__hi.. - (1 - phi_bar_0_2_0_37_0_)*0 - (0 + 0 + 6746186.7206468787) =l= 0 ;
c15_378__hi.. - (1 - phi_bar_0_2_0_37_1_)*7519529.278046605 - (77840.616007463977*x_0_2_ + (-62814.25968562618)*y_0_2_ + (-13535987.190332137)) =l= 0 ;
c15_379__hi.. - (1 - phi_bar_0_2_0_37_2_)*8762329.8549477439 - (0 + 19500*y_0_2_ + (-6746186.7206468787) + (-1385719.9190296829)) =l= 0 ;
c15_380__hi.. - (1 - phi_bar_0_2_0_37_3_)*15875254.770399526 - ((-77840.616007463977)*x_0_2_ + 82314.25968562618*y_0_2_ + 12150267.271302454) =l= 0 ;
c15_381__hi.. - (1 - phi_bar_0_2_0_39_0_)*6682329.854947743 - (0 + 19500*y_0_2_ + (-4666186.7206468787) + (-1385719.9190296829)) =l= 0 ;
c15_382__hi.. - (1 - phi_bar_0_2_0_39_1_)*0 - ((-24000)*x_0_2_ + 0 + 8780187.699800126 + 5549718.4502998106) =l= 0 ;
c15_383__hi.. - (1 - phi_bar_0_2_0_39_2_)*0 - (0 + (-19500)*y_0_2_ + 6746186.7206468787 + 1385719.9190296829) =l= 0 ;
c15_384__hi.. - (1 - phi_bar_0_2_0_39_3_)*8077356.5440301839 - (24000*x_0_2_ + 0 + (-6700187.699800126) + (-5549718.4502998106)) =l= 0 ;
c15_385__hi.. - (1 - phi_bar_0_2_1_2_0_)*0 - (0 + 0 + 2267504.6840540175) =l= 0 ;
c15_386__hi.. - (1 - phi_bar_0_2_1_2_1_)*35679713.49055816 - (26163.515585238667*x_0_2_ + 119935.05201075121*y_0_2_ + (-36350976.018232167)) =l= 0 ;
c15_387__hi.. - (1 - phi_bar_0_2_1_2_2_)*5151670.873244172 - (0 + 19500*y_0_2_ + (-2267504.6840540175) + (-2253742.973918973)) =l= 0 ;
c15_388__hi.. - (1 - phi_bar_0_2_1_2_3_)*0 - ((-26163.515585238667)*x_0_2_ + (-100435.05201075121)*y_0_2_ + 34097233.0443132) =l= 0 ;
c15_389__hi.. - (1 - phi_bar_0_2_1_3_0_)*0 - (0 + 0 + 12793072.214480128) =l= 0 ;
c15_390__hi.. - (1 - phi_bar_0_2_1_3_1_)*19222654.774907723 - (2163.515585238667*x_0_2_ + 119935.05201075121*y_0_2_ + (-15721367.696511978)) =l= 0 ;
c15_391__hi.. - (1 - phi_bar_0_2_1_3_2_)*0 - ((-24000)*x_0_2_ + 0 + (-12793072.214480128) + 20629608.321720194) =l= 0 ;
c15_392__hi.. - (1 - phi_bar_0_2_1_3_3_)*0 - ((-26163.515585238667)*x_0_2_ + (-119935.05201075121)*y_0_2_ + 36350976.018232167) =l= 0 ;
c15_393__hi.. - (1 - phi_bar_0_2_1_4_0_)*3071670.8732441729 - (0 + 19500*y_0_2_ + (-187504.68405401788) + (-2253742.973918973)) =l= 0 ;
c15_394__hi.. - (1 - phi_bar_0_2_1_4_1_)*0 - ((-24000)*x_0_2_ + 0 + (-10713072.214480128) + 20629608.321720194) =l= 0 ;
c15_395__hi.. - (1 - phi_bar_0_2_1_4_2_)*0 - (0 + (-19500)*y_0_2_ + 2267504.6840540175 + 2253742.973918973) =l= 0 ;
c15_396__hi.. - (1 - phi_bar_0_2_1_4_3_)*3663986.5011703135 - (24000*x_0_2_ + 0 + 12793072.214480128 + (-20629608.321720194)) =l= 0 ;
c15_397__hi.. - (1 - phi_bar_0_2_1_7_0_)*0 - (0 + 0 + 2581928.121288942) =l= 0 ;
c15_398__hi.. - (1 - phi_bar_0_2_1_7_1_)*32271100.90768608 - (27663.515585238667*x_0_2_ + 89935.05201075121*y_0_2_ + (-34173029.655387416)) =l= 0 ;
c15_399__hi.. - (1 - phi_bar_0_2_1_7_2_)*5687953.2481091088 - (0 + 21000*y_0_2_ + (-2581928.121288942) + (-2427107.8180665867)) =l= 0 ;
c15_400__hi.. - (1 - phi_bar_0_2_1_7_3_)*0 - ((-27663.515585238667)*x_0_2_ + (-68935.05201075121)*y_0_2_ + 31745921.837320834) =l= 0 ;
c15_401__hi.. - (1 - phi_bar_0_2_1_8_0_)*0 - (0 + 0 + 8993505.201075121) =l= 0 ;
c15_402__hi.. - (1 - phi_bar_0_2_1_8_1_)*16842608.361763794 - (5163.515585238667*x_0_2_ + 89935.05201075121*y_0_2_ + (-14832771.853774738)) =l= 0 ;
c15_403__hi.. - (1 - phi_bar_0_2_1_8_2_)*0 - ((-22500)*x_0_2_ + 0 + (-8993505.201075121) + 19340257.801612683) =l= 0 ;
c15_404__hi.. - (1 - phi_bar_0_2_1_8_3_)*0 - ((-27663.515585238667)*x_0_2_ + (-89935.05201075121)*y_0_2_ + 34173029.655387416) =l= 0 ;
c15_405__hi.. - (1 - phi_bar_0_2_1_9_0_)*3587953.2481091092 - (0 + 21000*y_0_2_ + (-481928.12128894217) + (-2427107.8180665867)) =l= 0 ;
c15_406__hi.. - (1 - phi_bar_0_2_1_9_1_)*0 - ((-22500)*x_0_2_ + 0 + (-6893505.2010751218) + 19340257.801612683) =l= 0 ;
c15_407__hi.. - (1 - phi_bar_0_2_1_9_2_)*0 - (0 + (-21000)*y_0_2_ + 2581928.121288942 + 2427107.8180665867) =l= 0 ;
c15_408__hi.. - (1 - phi_bar_0_2_1_9_3_)*6434987.3448471678 - (22500*x_0_2_ + 0 + 8993505.201075121 + (-19340257.801612683)) =l= 0 ;
c15_409__hi.. - (1 - phi_bar_0_2_1_12_0_)*0 - (0 + 0 + 1744234.3723492445) =l= 0 ;
c15_410__hi.. - (1 - phi_bar_0_2_1_12_1_)*26583497.047727678 - (26163.515585238667*x_0_2_ + 58435.05201075121*y_0_2_ + (-29243017.408180024)) =l= 0 ;
c15_411__hi.. - (1 - phi_bar_0_2_1_12_2_)*3962823.7486493634 - (0 + 15000*y_0_2_ + (-1744234.3723492445) + (-1733648.4414761332)) =l= 0 ;
c15_412__hi.. - (1 - phi_bar_0_2_1_12_3_)*0 - ((-26163.515585238667)*x_0_2_ + (-43435.05201075121)*y_0_2_ + 27509368.96670389) =l= 0 ;
c15_413__hi.. - (1 - phi_bar_0_2_1_13_0_)*0 - (0 + 0 + 6622639.227885139) =l= 0 ;
c15_414__hi.. - (1 - phi_bar_0_2_1_13_1_)*9097872.162349082 - (663.51558523866697*x_0_2_ + 58435.05201075121*y_0_2_ + (-7324058.566352318)) =l= 0 ;
c15_415__hi.. - (1 - phi_bar_0_2_1_13_2_)*0 - ((-25500)*x_0_2_ + 0 + (-6622639.227885139) + 21918958.841827706) =l= 0 ;
c15_416__hi.. - (1 - phi_bar_0_2_1_13_3_)*0 - ((-26163.515585238667)*x_0_2_ + (-58435.05201075121)*y_0_2_ + 29243017.408180024) =l= 0 ;
c15_417__hi.. - (1 - phi_bar_0_2_1_14_0_)*2262823.7486493634 - (0 + 15000*y_0_2_ + (-44234.372349244586) + (-1733648.4414761332)) =l= 0 ;
c15_418__hi.. - (1 - phi_bar_0_2_1_14_1_)*0 - ((-25500)*x_0_2_ + 0 + (-4922639.227885139) + 21918958.841827706) =l= 0 ;
c15_419__hi.. - (1 - phi_bar_0_2_1_14_2_)*0 - (0 + (-15000)*y_0_2_ + 1744234.3723492445 + 1733648.4414761332) =l= 0 ;
c15_420__hi.. - (1 - phi_bar_0_2_1_14_3_)*10862985.657493455 - (25500*x_0_2_ + 0 + 6622639.227885139 + (-21918958.841827706)) =l= 0 ;
c15_421__hi.. - (1 - phi_bar_0_2_1_17_0_)*0 - (0 + 0 + 2721928.121288942) =l= 0 ;
c15_422__hi.. - (1 - phi_bar_0_2_1_17_1_)*24647168.509843767 - (29163.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-28701151.253738008)) =l= 0 ;
c15_423__hi.. - (1 - phi_bar_0_2_1_17_2_)*5827953.2481091088 - (0 + 21000*y_0_2_ + (-2721928.121288942) + (-2427107.8180665867)) =l= 0 ;
c15_424__hi.. - (1 - phi_bar_0_2_1_17_3_)*0 - ((-29163.515585238667)*x_0_2_ + (-10435.052010751213)*y_0_2_ + 26274043.435671419) =l= 0 ;
c15_425__hi.. - (1 - phi_bar_0_2_1_18_0_)*0 - (0 + 0 + 3562639.2278851387) =l= 0 ;
c15_426__hi.. - (1 - phi_bar_0_2_1_18_1_)*7161543.624465175 - (3663.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-6782192.4119103048)) =l= 0 ;
c15_427__hi.. - (1 - phi_bar_0_2_1_18_2_)*0 - ((-25500)*x_0_2_ + 0 + (-3562639.2278851387) + 21918958.841827706) =l= 0 ;
c15_428__hi.. - (1 - phi_bar_0_2_1_18_3_)*0 - ((-29163.515585238667)*x_0_2_ + (-31435.052010751213)*y_0_2_ + 28701151.253738008) =l= 0 ;
c15_429__hi.. - (1 - phi_bar_0_2_1_19_0_)*3447953.2481091092 - (0 + 21000*y_0_2_ + (-341928.12128894217) + (-2427107.8180665867)) =l= 0 ;
c15_430__hi.. - (1 - phi_bar_0_2_1_19_1_)*0 - ((-25500)*x_0_2_ + 0 + (-1182639.2278851387) + 21918958.841827706) =l= 0 ;
c15_431__hi.. - (1 - phi_bar_0_2_1_19_2_)*0 - (0 + (-21000)*y_0_2_ + 2721928.121288942 + 2427107.8180665867) =l= 0 ;
c15_432__hi.. - (1 - phi_bar_0_2_1_19_3_)*13922985.657493455 - (25500*x_0_2_ + 0 + 3562639.2278851387 + (-21918958.841827706)) =l= 0 ;
c15_433__hi.. - (1 - phi_bar_0_2_1_22_0_)*0 - (0 + 0 + 6297504.684054018) =l= 0 ;
c15_434__hi.. - (1 - phi_bar_0_2_1_22_1_)*67343405.81450088 - (72663.51558523866*x_0_2_ + 118435.05201075121*y_0_2_ + (-76147477.29741743)) =l= 0 ;
c15_435__hi.. - (1 - phi_bar_0_2_1_22_2_)*9181670.873244173 - (0 + 19500*y_0_2_ + (-6297504.684054018) + (-2253742.973918973)) =l= 0 ;
c15_436__hi.. - (1 - phi_bar_0_2_1_22_3_)*0 - ((-72663.51558523866)*x_0_2_ + (-98935.05201075121)*y_0_2_ + 73893734.323498458) =l= 0 ;
c15_437__hi.. - (1 - phi_bar_0_2_1_23_0_)*0 - (0 + 0 + 13422639.227885138) =l= 0 ;
c15_438__hi.. - (1 - phi_bar_0_2_1_23_1_)*49857780.929122299 - (47163.515585238667*x_0_2_ + 118435.05201075121*y_0_2_ + (-54228518.455589734)) =l= 0 ;
c15_439__hi.. - (1 - phi_bar_0_2_1_23_2_)*0 - ((-25500)*x_0_2_ + 0 + (-13422639.227885138) + 21918958.841827706) =l= 0 ;
c15_440__hi.. - (1 - phi_bar_0_2_1_23_3_)*0 - ((-72663.51558523866)*x_0_2_ + (-118435.05201075121)*y_0_2_ + 76147477.29741743) =l= 0 ;
c15_441__hi.. - (1 - phi_bar_0_2_1_24_0_)*6971670.873244172 - (0 + 19500*y_0_2_ + (-4087504.6840540175) + (-2253742.973918973)) =l= 0 ;
c15_442__hi.. - (1 - phi_bar_0_2_1_24_1_)*0 - ((-25500)*x_0_2_ + 0 + (-11212639.227885138) + 21918958.841827706) =l= 0 ;
c15_443__hi.. - (1 - phi_bar_0_2_1_24_2_)*0 - (0 + (-19500)*y_0_2_ + 6297504.684054018 + 2253742.973918973) =l= 0 ;
c15_444__hi.. - (1 - phi_bar_0_2_1_24_3_)*4062985.6574934553 - (25500*x_0_2_ + 0 + 13422639.227885138 + (-21918958.841827706)) =l= 0 ;
c15_445__hi.. - (1 - phi_bar_0_2_1_27_0_)*0 - (0 + 0 + 5693081.2468190929) =l= 0 ;
c15_446__hi.. - (1 - phi_bar_0_2_1_27_1_)*61877660.892172486 - (71163.51558523866*x_0_2_ + 88435.05201075121*y_0_2_ + (-71390829.89435765)) =l= 0 ;
c15_447__hi.. - (1 - phi_bar_0_2_1_27_2_)*8355388.498379236 - (0 + 18000*y_0_2_ + (-5693081.2468190929) + (-2080378.12977136)) =l= 0 ;
c15_448__hi.. - (1 - phi_bar_0_2_1_27_3_)*0 - ((-71163.51558523866)*x_0_2_ + (-70435.05201075121)*y_0_2_ + 69310451.76458628) =l= 0 ;
c15_449__hi.. - (1 - phi_bar_0_2_1_28_0_)*0 - (0 + 0 + 8843505.201075121) =l= 0 ;
c15_450__hi.. - (1 - phi_bar_0_2_1_28_1_)*46449168.346250206 - (48663.515585238667*x_0_2_ + 88435.05201075121*y_0_2_ + (-52050572.092744976)) =l= 0 ;
c15_451__hi.. - (1 - phi_bar_0_2_1_28_2_)*0 - ((-22500)*x_0_2_ + 0 + (-8843505.201075121) + 19340257.801612683) =l= 0 ;
c15_452__hi.. - (1 - phi_bar_0_2_1_28_3_)*0 - ((-71163.51558523866)*x_0_2_ + (-88435.05201075121)*y_0_2_ + 71390829.89435765) =l= 0 ;
c15_453__hi.. - (1 - phi_bar_0_2_1_29_0_)*6555388.498379236 - (0 + 18000*y_0_2_ + (-3893081.2468190934) + (-2080378.12977136)) =l= 0 ;
c15_454__hi.. - (1 - phi_bar_0_2_1_29_1_)*0 - ((-22500)*x_0_2_ + 0 + (-7043505.2010751218) + 19340257.801612683) =l= 0 ;
c15_455__hi.. - (1 - phi_bar_0_2_1_29_2_)*0 - (0 + (-18000)*y_0_2_ + 5693081.2468190929 + 2080378.12977136) =l= 0 ;
c15_456__hi.. - (1 - phi_bar_0_2_1_29_3_)*6584987.3448471678 - (22500*x_0_2_ + 0 + 8843505.201075121 + (-19340257.801612683)) =l= 0 ;
c15_457__hi.. - (1 - phi_bar_0_2_1_32_0_)*0 - (0 + 0 + 4944234.3723492445) =l= 0 ;
c15_458__hi.. - (1 - phi_bar_0_2_1_32_1_)*59719473.41665858 - (74163.51558523866*x_0_2_ + 59935.05201075121*y_0_2_ + (-70675598.89576803)) =l= 0 ;
c15_459__hi.. - (1 - phi_bar_0_2_1_32_2_)*7162823.748649364 - (0 + 15000*y_0_2_ + (-4944234.3723492445) + (-1733648.4414761332)) =l= 0 ;
c15_460__hi.. - (1 - phi_bar_0_2_1_32_3_)*0 - ((-74163.51558523866)*x_0_2_ + (-44935.05201075121)*y_0_2_ + 68941950.45429189) =l= 0 ;
c15_461__hi.. - (1 - phi_bar_0_2_1_33_0_)*0 - (0 + 0 + 6393072.214480128) =l= 0 ;
c15_462__hi.. - (1 - phi_bar_0_2_1_33_1_)*43262414.70100813 - (50163.515585238667*x_0_2_ + 59935.05201075121*y_0_2_ + (-50045990.57404783)) =l= 0 ;
c15_463__hi.. - (1 - phi_bar_0_2_1_33_2_)*0 - ((-24000)*x_0_2_ + 0 + (-6393072.214480128) + 20629608.321720194) =l= 0 ;
c15_464__hi.. - (1 - phi_bar_0_2_1_33_3_)*0 - ((-74163.51558523866)*x_0_2_ + (-59935.05201075121)*y_0_2_ + 70675598.89576803) =l= 0 ;
c15_465__hi.. - (1 - phi_bar_0_2_1_34_0_)*5562823.748649364 - (0 + 15000*y_0_2_ + (-3344234.372349245) + (-1733648.4414761332)) =l= 0 ;
c15_466__hi.. - (1 - phi_bar_0_2_1_34_1_)*0 - ((-24000)*x_0_2_ + 0 + (-4793072.214480128) + 20629608.321720194) =l= 0 ;
c15_467__hi.. - (1 - phi_bar_0_2_1_34_2_)*0 - (0 + (-15000)*y_0_2_ + 4944234.3723492445 + 1733648.4414761332) =l= 0 ;
c15_468__hi.. - (1 - phi_bar_0_2_1_34_3_)*10063986.501170313 - (24000*x_0_2_ + 0 + 6393072.214480128 + (-20629608.321720194)) =l= 0 ;
c15_469__hi.. - (1 - phi_bar_0_2_1_37_0_)*0 - (0 + 0 + 6167504.684054018) =l= 0 ;
c15_470__hi.. - (1 - phi_bar_0_2_1_37_1_)*53447021.262232035 - (71163.51558523866*x_0_2_ + 31435.052010751213*y_0_2_ + (-64802965.81674834)) =l= 0 ;
c15_471__hi.. - (1 - phi_bar_0_2_1_37_2_)*9051670.873244173 - (0 + 19500*y_0_2_ + (-6167504.684054018) + (-2253742.973918973)) =l= 0 ;
c15_472__hi.. - (1 - phi_bar_0_2_1_37_3_)*0 - ((-71163.51558523866)*x_0_2_ + (-11935.052010751213)*y_0_2_ + 62549222.842829369) =l= 0 ;
c15_473__hi.. - (1 - phi_bar_0_2_1_38_0_)*0 - (0 + 0 + 3353072.2144801286) =l= 0 ;
c15_474__hi.. - (1 - phi_bar_0_2_1_38_1_)*36989962.5465816 - (47163.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-44173357.49502816)) =l= 0 ;
c15_475__hi.. - (1 - phi_bar_0_2_1_38_2_)*0 - ((-24000)*x_0_2_ + 0 + (-3353072.2144801286) + 20629608.321720194) =l= 0 ;
c15_476__hi.. - (1 - phi_bar_0_2_1_38_3_)*0 - ((-71163.51558523866)*x_0_2_ + (-31435.052010751213)*y_0_2_ + 64802965.81674834) =l= 0 ;
c15_477__hi.. - (1 - phi_bar_0_2_1_39_0_)*6971670.873244172 - (0 + 19500*y_0_2_ + (-4087504.6840540175) + (-2253742.973918973)) =l= 0 ;
c15_478__hi.. - (1 - phi_bar_0_2_1_39_1_)*0 - ((-24000)*x_0_2_ + 0 + (-1273072.2144801286) + 20629608.321720194) =l= 0 ;
c15_479__hi.. - (1 - phi_bar_0_2_1_39_2_)*0 - (0 + (-19500)*y_0_2_ + 6167504.684054018 + 2253742.973918973) =l= 0 ;
c15_480__hi.. - (1 - phi_bar_0_2_1_39_3_)*13103986.501170313 - (24000*x_0_2_ + 0 + 3353072.2144801286 + (-20629608.321720194)) =l= 0 ;
c15_481__hi.. - (1 - phi_bar_0_2_2_2_0_)*0 - (0 + 0 + 2693973.7527431329) =l= 0 ;
c15_482__hi.. - (1 - phi_bar_0_2_2_2_1_)*32100041.21035733 - (31084.312531651536*x_0_2_ + 110567.58843360975*y_0_2_ + (-33929659.39764592)) =l= 0 ;
c15_483__hi.. - (1 - phi_bar_0_2_2_2_2_)*4938436.338899615 - (0 + 19500*y_0_2_ + (-2693973.7527431329) + (-1614039.3708853005)) =l= 0 ;
c15_484__hi.. - (1 - phi_bar_0_2_2_2_3_)*0 - ((-31084.312531651536)*x_0_2_ + (-91067.58843360975)*y_0_2_ + 32315620.026760619) =l= 0 ;
c15_485__hi.. - (1 - phi_bar_0_2_2_3_0_)*0 - (0 + 0 + 11793876.09958504) =l= 0 ;
c15_486__hi.. - (1 - phi_bar_0_2_2_3_1_)*17141776.66704952 - (7084.312531651536*x_0_2_ + 110567.58843360975*y_0_2_ + (-14798845.24826836)) =l= 0 ;
c15_487__hi.. - (1 - phi_bar_0_2_2_3_2_)*483457.9562772298 - ((-24000)*x_0_2_ + 0 + (-11793876.09958504) + 19130814.149377562) =l= 0 ;
c15_488__hi.. - (1 - phi_bar_0_2_2_3_3_)*0 - ((-31084.312531651536)*x_0_2_ + (-110567.58843360975)*y_0_2_ + 33929659.39764592) =l= 0 ;
c15_489__hi.. - (1 - phi_bar_0_2_2_4_0_)*2858436.338899615 - (0 + 19500*y_0_2_ + (-613973.7527431331) + (-1614039.3708853005)) =l= 0 ;
c15_490__hi.. - (1 - phi_bar_0_2_2_4_1_)*0 - ((-24000)*x_0_2_ + 0 + (-9713876.099585039) + 19130814.149377562) =l= 0 ;
c15_491__hi.. - (1 - phi_bar_0_2_2_4_2_)*0 - (0 + (-19500)*y_0_2_ + 2693973.7527431329 + 1614039.3708853005) =l= 0 ;
c15_492__hi.. - (1 - phi_bar_0_2_2_4_3_)*3164388.44372277 - (24000*x_0_2_ + 0 + 11793876.09958504 + (-19130814.149377562)) =l= 0 ;
c15_493__hi.. - (1 - phi_bar_0_2_2_7_0_)*0 - (0 + 0 + 3041202.5029541436) =l= 0 ;
c15_494__hi.. - (1 - phi_bar_0_2_2_7_1_)*29581913.380996402 - (32584.312531651536*x_0_2_ + 80567.58843360975*y_0_2_ + (-32642197.788312323)) =l= 0 ;
c15_495__hi.. - (1 - phi_bar_0_2_2_7_2_)*5458316.0572765088 - (0 + 21000*y_0_2_ + (-3041202.5029541436) + (-1738196.2455687851)) =l= 0 ;
c15_496__hi.. - (1 - phi_bar_0_2_2_7_3_)*0 - ((-32584.312531651536)*x_0_2_ + (-59567.58843360975)*y_0_2_ + 30904001.54274354) =l= 0 ;
c15_497__hi.. - (1 - phi_bar_0_2_2_8_0_)*0 - (0 + 0 + 8056758.843360975) =l= 0 ;
c15_498__hi.. - (1 - phi_bar_0_2_2_8_1_)*15558540.371645333 - (10084.312531651536*x_0_2_ + 80567.58843360975*y_0_2_ + (-14707059.523270862)) =l= 0 ;
c15_499__hi.. - (1 - phi_bar_0_2_2_8_2_)*0 - ((-22500)*x_0_2_ + 0 + (-8056758.843360975) + 17935138.265041463) =l= 0 ;
c15_500__hi.. - (1 - phi_bar_0_2_2_8_3_)*0 - ((-32584.312531651536)*x_0_2_ + (-80567.58843360975)*y_0_2_ + 32642197.788312323) =l= 0 ;
c15_501__hi.. - (1 - phi_bar_0_2_2_9_0_)*3358316.0572765088 - (0 + 21000*y_0_2_ + (-941202.5029541433) + (-1738196.2455687851)) =l= 0 ;
c15_502__hi.. - (1 - phi_bar_0_2_2_9_1_)*0 - ((-22500)*x_0_2_ + 0 + (-5956758.843360975) + 17935138.265041463) =l= 0 ;
c15_503__hi.. - (1 - phi_bar_0_2_2_9_2_)*0 - (0 + (-21000)*y_0_2_ + 3041202.5029541436 + 1738196.2455687851) =l= 0 ;
c15_504__hi.. - (1 - phi_bar_0_2_2_9_3_)*5966614.1659900947 - (22500*x_0_2_ + 0 + 8056758.843360975 + (-17935138.265041463)) =l= 0 ;
c15_505__hi.. - (1 - phi_bar_0_2_2_12_0_)*0 - (0 + 0 + 2072287.5021101022) =l= 0 ;
c15_506__hi.. - (1 - phi_bar_0_2_2_12_1_)*25021351.515556116 - (31084.312531651536*x_0_2_ + 49067.58843360975*y_0_2_ + (-28839227.535623048)) =l= 0 ;
c15_507__hi.. - (1 - phi_bar_0_2_2_12_2_)*3798797.183768934 - (0 + 15000*y_0_2_ + (-2072287.5021101022) + (-1241568.7468348464)) =l= 0 ;
c15_508__hi.. - (1 - phi_bar_0_2_2_12_3_)*0 - ((-31084.312531651536)*x_0_2_ + (-34067.58843360975)*y_0_2_ + 27597658.788788203) =l= 0 ;
c15_509__hi.. - (1 - phi_bar_0_2_2_13_0_)*0 - (0 + 0 + 5560993.3558091056) =l= 0 ;
c15_510__hi.. - (1 - phi_bar_0_2_2_13_1_)*9128195.438291572 - (5584.312531651536*x_0_2_ + 49067.58843360975*y_0_2_ + (-8512737.501909393)) =l= 0 ;
c15_511__hi.. - (1 - phi_bar_0_2_2_13_2_)*0 - ((-25500)*x_0_2_ + 0 + (-5560993.3558091056) + 20326490.033713657) =l= 0 ;
c15_512__hi.. - (1 - phi_bar_0_2_2_13_3_)*0 - ((-31084.312531651536)*x_0_2_ + (-49067.58843360975)*y_0_2_ + 28839227.535623048) =l= 0 ;
c15_513__hi.. - (1 - phi_bar_0_2_2_14_0_)*2098797.1837689346 - (0 + 15000*y_0_2_ + (-372287.50211010227) + (-1241568.7468348464)) =l= 0 ;
c15_514__hi.. - (1 - phi_bar_0_2_2_14_1_)*0 - ((-25500)*x_0_2_ + 0 + (-3860993.3558091056) + 20326490.033713657) =l= 0 ;
c15_515__hi.. - (1 - phi_bar_0_2_2_14_2_)*0 - (0 + (-15000)*y_0_2_ + 2072287.5021101022 + 1241568.7468348464) =l= 0 ;
c15_516__hi.. - (1 - phi_bar_0_2_2_14_3_)*10332162.72145544 - (25500*x_0_2_ + 0 + 5560993.3558091056 + (-20326490.033713657)) =l= 0 ;
c15_517__hi.. - (1 - phi_bar_0_2_2_17_0_)*0 - (0 + 0 + 3181202.5029541436) =l= 0 ;
c15_518__hi.. - (1 - phi_bar_0_2_2_17_1_)*23783417.156483695 - (34084.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-28995755.559992522)) =l= 0 ;
c15_519__hi.. - (1 - phi_bar_0_2_2_17_2_)*5598316.0572765088 - (0 + 21000*y_0_2_ + (-3181202.5029541436) + (-1738196.2455687851)) =l= 0 ;
c15_520__hi.. - (1 - phi_bar_0_2_2_17_3_)*0 - ((-34084.312531651536)*x_0_2_ + (-1067.5884336097515)*y_0_2_ + 27257559.31442374) =l= 0 ;
c15_521__hi.. - (1 - phi_bar_0_2_2_18_0_)*0 - (0 + 0 + 2500993.3558091056) =l= 0 ;
c15_522__hi.. - (1 - phi_bar_0_2_2_18_1_)*7890261.079219149 - (8584.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-8669265.526278864)) =l= 0 ;
c15_523__hi.. - (1 - phi_bar_0_2_2_18_2_)*0 - ((-25500)*x_0_2_ + 0 + (-2500993.3558091056) + 20326490.033713657) =l= 0 ;
c15_524__hi.. - (1 - phi_bar_0_2_2_18_3_)*0 - ((-34084.312531651536)*x_0_2_ + (-22067.58843360975)*y_0_2_ + 28995755.559992522) =l= 0 ;
c15_525__hi.. - (1 - phi_bar_0_2_2_19_0_)*3218316.0572765088 - (0 + 21000*y_0_2_ + (-801202.5029541433) + (-1738196.2455687851)) =l= 0 ;
c15_526__hi.. - (1 - phi_bar_0_2_2_19_1_)*0 - ((-25500)*x_0_2_ + 0 + (-120993.35580910556) + 20326490.033713657) =l= 0 ;
c15_527__hi.. - (1 - phi_bar_0_2_2_19_2_)*0 - (0 + (-21000)*y_0_2_ + 3181202.5029541436 + 1738196.2455687851) =l= 0 ;
c15_528__hi.. - (1 - phi_bar_0_2_2_19_3_)*13392162.721455442 - (25500*x_0_2_ + 0 + 2500993.3558091056 + (-20326490.033713657)) =l= 0 ;
c15_529__hi.. - (1 - phi_bar_0_2_2_22_0_)*0 - (0 + 0 + 6723973.752743134) =l= 0 ;
c15_530__hi.. - (1 - phi_bar_0_2_2_22_1_)*60909027.794850327 - (77584.31253165153*x_0_2_ + 109067.58843360975*y_0_2_ + (-70871454.93738146)) =l= 0 ;
c15_531__hi.. - (1 - phi_bar_0_2_2_22_2_)*8968436.338899616 - (0 + 19500*y_0_2_ + (-6723973.752743134) + (-1614039.3708853005)) =l= 0 ;
c15_532__hi.. - (1 - phi_bar_0_2_2_22_3_)*0 - ((-77584.31253165153)*x_0_2_ + (-89567.58843360975)*y_0_2_ + 69257415.56649616) =l= 0 ;
c15_533__hi.. - (1 - phi_bar_0_2_2_23_0_)*0 - (0 + 0 + 12360993.355809106) =l= 0 ;
c15_534__hi.. - (1 - phi_bar_0_2_2_23_1_)*45015871.717585787 - (52084.312531651536*x_0_2_ + 109067.58843360975*y_0_2_ + (-50544964.903667808)) =l= 0 ;
c15_535__hi.. - (1 - phi_bar_0_2_2_23_2_)*343674.0785445608 - ((-25500)*x_0_2_ + 0 + (-12360993.355809106) + 20326490.033713657) =l= 0 ;
c15_536__hi.. - (1 - phi_bar_0_2_2_23_3_)*0 - ((-77584.31253165153)*x_0_2_ + (-109067.58843360975)*y_0_2_ + 70871454.93738146) =l= 0 ;
c15_537__hi.. - (1 - phi_bar_0_2_2_24_0_)*6758436.338899615 - (0 + 19500*y_0_2_ + (-4513973.752743133) + (-1614039.3708853005)) =l= 0 ;
c15_538__hi.. - (1 - phi_bar_0_2_2_24_1_)*0 - ((-25500)*x_0_2_ + 0 + (-10150993.355809106) + 20326490.033713657) =l= 0 ;
c15_539__hi.. - (1 - phi_bar_0_2_2_24_2_)*0 - (0 + (-19500)*y_0_2_ + 6723973.752743134 + 1614039.3708853005) =l= 0 ;
c15_540__hi.. - (1 - phi_bar_0_2_2_24_3_)*3532162.7214554399 - (25500*x_0_2_ + 0 + 12360993.355809106 + (-20326490.033713657)) =l= 0 ;
c15_541__hi.. - (1 - phi_bar_0_2_2_27_0_)*0 - (0 + 0 + 6086745.0025321236) =l= 0 ;
c15_542__hi.. - (1 - phi_bar_0_2_2_27_1_)*56521116.89757593 - (76084.31253165153*x_0_2_ + 79067.58843360975*y_0_2_ + (-67192641.55937567)) =l= 0 ;
c15_543__hi.. - (1 - phi_bar_0_2_2_27_2_)*8158556.6205227226 - (0 + 18000*y_0_2_ + (-6086745.0025321236) + (-1489882.4962018158)) =l= 0 ;
c15_544__hi.. - (1 - phi_bar_0_2_2_27_3_)*0 - ((-76084.31253165153)*x_0_2_ + (-61067.58843360975)*y_0_2_ + 65702759.06317385) =l= 0 ;
c15_545__hi.. - (1 - phi_bar_0_2_2_28_0_)*0 - (0 + 0 + 7906758.843360975) =l= 0 ;
c15_546__hi.. - (1 - phi_bar_0_2_2_28_1_)*42497743.888224848 - (53584.312531651536*x_0_2_ + 79067.58843360975*y_0_2_ + (-49257503.2943342)) =l= 0 ;
c15_547__hi.. - (1 - phi_bar_0_2_2_28_2_)*0 - ((-22500)*x_0_2_ + 0 + (-7906758.843360975) + 17935138.265041463) =l= 0 ;
c15_548__hi.. - (1 - phi_bar_0_2_2_28_3_)*0 - ((-76084.31253165153)*x_0_2_ + (-79067.58843360975)*y_0_2_ + 67192641.55937567) =l= 0 ;
c15_549__hi.. - (1 - phi_bar_0_2_2_29_0_)*6358556.6205227226 - (0 + 18000*y_0_2_ + (-4286745.0025321236) + (-1489882.4962018158)) =l= 0 ;
c15_550__hi.. - (1 - phi_bar_0_2_2_29_1_)*0 - ((-22500)*x_0_2_ + 0 + (-6106758.843360975) + 17935138.265041463) =l= 0 ;
c15_551__hi.. - (1 - phi_bar_0_2_2_29_2_)*0 - (0 + (-18000)*y_0_2_ + 6086745.0025321236 + 1489882.4962018158) =l= 0 ;
c15_552__hi.. - (1 - phi_bar_0_2_2_29_3_)*6116614.1659900947 - (22500*x_0_2_ + 0 + 7906758.843360975 + (-17935138.265041463)) =l= 0 ;
c15_553__hi.. - (1 - phi_bar_0_2_2_32_0_)*0 - (0 + 0 + 5272287.502110102) =l= 0 ;
c15_554__hi.. - (1 - phi_bar_0_2_2_32_1_)*55110531.570337616 - (79084.31253165153*x_0_2_ + 50567.58843360975*y_0_2_ + (-67225012.70906165)) =l= 0 ;
c15_555__hi.. - (1 - phi_bar_0_2_2_32_2_)*6998797.1837689346 - (0 + 15000*y_0_2_ + (-5272287.502110102) + (-1241568.7468348464)) =l= 0 ;
c15_556__hi.. - (1 - phi_bar_0_2_2_32_3_)*0 - ((-79084.31253165153)*x_0_2_ + (-35567.58843360975)*y_0_2_ + 65983443.962226808) =l= 0 ;
c15_557__hi.. - (1 - phi_bar_0_2_2_33_0_)*0 - (0 + 0 + 5393876.0995850405) =l= 0 ;
c15_558__hi.. - (1 - phi_bar_0_2_2_33_1_)*40152267.02702981 - (55084.312531651536*x_0_2_ + 50567.58843360975*y_0_2_ + (-48094198.559684098)) =l= 0 ;
c15_559__hi.. - (1 - phi_bar_0_2_2_33_2_)*0 - ((-24000)*x_0_2_ + 0 + (-5393876.0995850405) + 19130814.149377562) =l= 0 ;
c15_560__hi.. - (1 - phi_bar_0_2_2_33_3_)*0 - ((-79084.31253165153)*x_0_2_ + (-50567.58843360975)*y_0_2_ + 67225012.70906165) =l= 0 ;
c15_561__hi.. - (1 - phi_bar_0_2_2_34_0_)*5398797.1837689346 - (0 + 15000*y_0_2_ + (-3672287.5021101017) + (-1241568.7468348464)) =l= 0 ;
c15_562__hi.. - (1 - phi_bar_0_2_2_34_1_)*0 - ((-24000)*x_0_2_ + 0 + (-3793876.0995850405) + 19130814.149377562) =l= 0 ;
c15_563__hi.. - (1 - phi_bar_0_2_2_34_2_)*0 - (0 + (-15000)*y_0_2_ + 5272287.502110102 + 1241568.7468348464) =l= 0 ;
c15_564__hi.. - (1 - phi_bar_0_2_2_34_3_)*9564388.443722767 - (24000*x_0_2_ + 0 + 5393876.0995850405 + (-19130814.149377562)) =l= 0 ;
c15_565__hi.. - (1 - phi_bar_0_2_2_37_0_)*0 - (0 + 0 + 6593973.752743134) =l= 0 ;
c15_566__hi.. - (1 - phi_bar_0_2_2_37_1_)*49960380.107272357 - (76084.31253165153*x_0_2_ + 22067.58843360975*y_0_2_ + (-62474680.32140325)) =l= 0 ;
c15_567__hi.. - (1 - phi_bar_0_2_2_37_2_)*8838436.338899616 - (0 + 19500*y_0_2_ + (-6593973.752743134) + (-1614039.3708853005)) =l= 0 ;
c15_568__hi.. - (1 - phi_bar_0_2_2_37_3_)*0 - ((-76084.31253165153)*x_0_2_ + (-2567.5884336097515)*y_0_2_ + 60860640.95051795) =l= 0 ;
c15_569__hi.. - (1 - phi_bar_0_2_2_38_0_)*0 - (0 + 0 + 2353876.0995850405) =l= 0 ;
c15_570__hi.. - (1 - phi_bar_0_2_2_38_1_)*35002115.56396455 - (52084.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-43343866.172025695)) =l= 0 ;
c15_571__hi.. - (1 - phi_bar_0_2_2_38_2_)*0 - ((-24000)*x_0_2_ + 0 + (-2353876.0995850405) + 19130814.149377562) =l= 0 ;
c15_572__hi.. - (1 - phi_bar_0_2_2_38_3_)*0 - ((-76084.31253165153)*x_0_2_ + (-22067.58843360975)*y_0_2_ + 62474680.32140325) =l= 0 ;
c15_573__hi.. - (1 - phi_bar_0_2_2_39_0_)*6758436.338899615 - (0 + 19500*y_0_2_ + (-4513973.752743133) + (-1614039.3708853005)) =l= 0 ;
c15_574__hi.. - (1 - phi_bar_0_2_2_39_1_)*0 - ((-24000)*x_0_2_ + 0 + (-273876.09958504036) + 19130814.149377562) =l= 0 ;
c15_575__hi.. - (1 - phi_bar_0_2_2_39_2_)*0 - (0 + (-19500)*y_0_2_ + 6593973.752743134 + 1614039.3708853005) =l= 0 ;
c15_576__hi.. - (1 - phi_bar_0_2_2_39_3_)*12604388.443722768 - (24000*x_0_2_ + 0 + 2353876.0995850405 + (-19130814.149377562)) =l= 0 ;
c16_1__hi.. 0 + 0 + 2939064.6633462925 - ((-0.012213028202578422) + 2939064.6755593205*phi_bar_0_1_0_2_0_) =l= 0 ;
c16_2__hi.. 33912.284577072605*x_0_1_ + 25645.316605850712*y_0_1_ + (-9471878.890321062) - ((-0.039536248079110464) + 2384166.2892107787*phi_bar_0_1_0_2_1_) =l= 0 ;
c16_3__hi.. 0 + 19500*y_0_1_ + (-2939064.6633462925) + (-1246403.0049805616) - ((-0.017473378304557363) + 0.017473378304557363*phi_bar_0_1_0_2_2_) =l= 0 ;
c16_4__hi.. (-33912.284577072605)*x_0_1_ + (-6145.316605850712)*y_0_1_ + 8225475.8853405016 - ((-0.03432346597698292) + 1006163.4699755795*phi_bar_0_1_0_2_3_) =l= 0 ;
c16_5__hi.. 0 + 0 + 2735500.4379574093 - ((-0.011367134726087214) + 2735500.449324544*phi_bar_0_1_0_3_0_) =l= 0 ;
c16_6__hi.. 9912.284577072603*x_0_1_ + 25645.316605850712*y_0_1_ + (-3928628.2333849487) - ((-0.01643932387044844) + 1018982.5169802151*phi_bar_0_1_0_3_1_) =l= 0 ;
c16_7__hi.. (-24000)*x_0_1_ + 0 + (-2735500.4379574093) + 5543250.6569361137 - ((-0.034501361792248504) + 0.034501361792248504*phi_bar_0_1_0_3_2_) =l= 0 ;
c16_8__hi.. (-33912.284577072605)*x_0_1_ + (-25645.316605850712)*y_0_1_ + 9471878.890321062 - ((-0.039536248079110464) + 2142020.8954401044*phi_bar_0_1_0_3_3_) =l= 0 ;
c16_9__hi.. 0 + 19500*y_0_1_ + (-859064.6633462922) + (-1246403.0049805616) - ((-0.008830118774350142) + 0.008830118774350142*phi_bar_0_1_0_4_0_) =l= 0 ;
c16_10__hi.. (-24000)*x_0_1_ + 0 + (-655500.4379574093) + 5543250.6569361137 - ((-0.025858102262041275) + 0.025858102262041275*phi_bar_0_1_0_4_1_) =l= 0 ;
c16_11__hi.. 0 + (-19500)*y_0_1_ + 2939064.6633462925 + 1246403.0049805616 - ((-0.017473378304557363) + 4074922.1010714136*phi_bar_0_1_0_4_2_) =l= 0 ;
c16_12__hi.. 24000*x_0_1_ + 0 + 2735500.4379574093 + (-5543250.6569361137) - ((-0.034501361792248504) + 4100684.22159241*phi_bar_0_1_0_4_3_) =l= 0 ;
c16_13__hi.. 0 + 0 + 2535468.3394149286 - ((-0.010535918696243634) + 2535468.349950847*phi_bar_0_1_0_6_0_) =l= 0 ;
c16_14__hi.. 35412.284577072605*x_0_1_ + (-25354.683394149288)*y_0_1_ + (-6558508.8125842549) - ((-0.027434296281961069) + 3491232.286595031*phi_bar_0_1_0_6_1_) =l= 0 ;
c16_15__hi.. 22500*x_0_1_ + 0 + (-2535468.3394149286) + (-5196797.4908776069) - ((-0.03222425657076984) + 0.03222425657076984*phi_bar_0_1_0_6_2_) =l= 0 ;
c16_16__hi.. (-12912.284577072603)*x_0_1_ + 25354.683394149288*y_0_1_ + 1361711.321706648 - ((-0.0057767082338344806) + 696794.62294411636*phi_bar_0_1_0_6_3_) =l= 0 ;
c16_17__hi.. 0 + 0 + 3305146.560526776 - ((-0.013734249763463786) + 3305146.574261026*phi_bar_0_1_0_7_0_) =l= 0 ;
c16_18__hi.. 35412.284577072605*x_0_1_ + (-4354.6833941492878)*y_0_1_ + (-7900788.971794091) - ((-0.032979304178287025) + 2268001.224176621*phi_bar_0_1_0_7_1_) =l= 0 ;
c16_19__hi.. 0 + 21000*y_0_1_ + (-3305146.560526776) + (-1342280.1592098356) - ((-0.019399242180979565) + 0.019399242180979565*phi_bar_0_1_0_7_2_) =l= 0 ;
c16_20__hi.. (-35412.284577072605)*x_0_1_ + 25354.683394149288*y_0_1_ + 6558508.8125842549 - ((-0.027434296281961069) + 1126862.8797889177*phi_bar_0_1_0_7_3_) =l= 0 ;
c16_21__hi.. 0 + 21000*y_0_1_ + (-1205146.5605267764) + (-1342280.1592098356) - ((-0.010672874386058817) + 0.010672874386058817*phi_bar_0_1_0_9_0_) =l= 0 ;
c16_22__hi.. (-22500)*x_0_1_ + 0 + 2535468.3394149286 + 5196797.4908776069 - ((-0.03222425657076984) + 2965536.6068263995*phi_bar_0_1_0_9_1_) =l= 0 ;
c16_23__hi.. 0 + (-21000)*y_0_1_ + 3305146.560526776 + 1342280.1592098356 - ((-0.019399242180979565) + 4528377.647889434*phi_bar_0_1_0_9_2_) =l= 0 ;
c16_24__hi.. 22500*x_0_1_ + 0 + (-435468.3394149288) + (-5196797.4908776069) - ((-0.02349788877584909) + 844391.4488957459*phi_bar_0_1_0_9_3_) =l= 0 ;
c16_25__hi.. 0 + 0 + 5763530.784670252 - ((-0.023949852106848007) + 5763530.8086201046*phi_bar_0_1_0_11_0_) =l= 0 ;
c16_26__hi.. 33912.284577072605*x_0_1_ + (-50854.683394149288)*y_0_1_ + (-4582144.0246280907) - ((-0.019294700754230499) + 4891260.3052330147*phi_bar_0_1_0_11_1_) =l= 0 ;
c16_27__hi.. 25500*x_0_1_ + 0 + (-5763530.784670252) + (-5889703.8229946215) - ((-0.048529968364644377) + 0.048529968364644377*phi_bar_0_1_0_11_2_) =l= 0 ;
c16_28__hi.. (-8412.284577072603)*x_0_1_ + 50854.683394149288*y_0_1_ + (-1307559.7983665308) - ((-0.005647645225149869) + 1063347.3646791764*phi_bar_0_1_0_11_3_) =l= 0 ;
c16_29__hi.. 0 + 0 + 2260818.97180484 - ((-0.0093946370789064759) + 2260818.9811994773*phi_bar_0_1_0_12_0_) =l= 0 ;
c16_30__hi.. 33912.284577072605*x_0_1_ + (-35854.683394149288)*y_0_1_ + (-5540915.5669208309) - ((-0.023229871058131957) + 4017523.8320514606*phi_bar_0_1_0_12_1_) =l= 0 ;
c16_31__hi.. 0 + 15000*y_0_1_ + (-2260818.97180484) + (-958771.5422927397) - ((-0.013441060234274894) + 0.013441060234274894*phi_bar_0_1_0_12_2_) =l= 0 ;
c16_32__hi.. (-33912.284577072605)*x_0_1_ + 50854.683394149288*y_0_1_ + 4582144.0246280907 - ((-0.019294700754230499) + 1550758.0448717407*phi_bar_0_1_0_12_3_) =l= 0 ;
c16_33__hi.. 0 + 15000*y_0_1_ + (-560818.9718048402) + (-958771.5422927397) - ((-0.006376857733624763) + 0.006376857733624763*phi_bar_0_1_0_14_0_) =l= 0 ;
c16_34__hi.. (-25500)*x_0_1_ + 0 + 5763530.784670252 + 5889703.8229946215 - ((-0.048529968364644377) + 6250941.49974573*phi_bar_0_1_0_14_1_) =l= 0 ;
c16_35__hi.. 0 + (-15000)*y_0_1_ + 2260818.97180484 + 958771.5422927397 - ((-0.013441060234274894) + 3134555.462362626*phi_bar_0_1_0_14_2_) =l= 0 ;
c16_36__hi.. 25500*x_0_1_ + 0 + (-4063530.7846702528) + (-5889703.8229946215) - ((-0.04146576586399425) + 0.04146576586399425*phi_bar_0_1_0_14_3_) =l= 0 ;
c16_37__hi.. 0 + 0 + 9503530.784670252 - ((-0.039491097608278299) + 9503530.82416135*phi_bar_0_1_0_16_0_) =l= 0 ;
c16_38__hi.. 36912.284577072605*x_0_1_ + (-83854.68339414929)*y_0_1_ + (-3165752.9637010768) - ((-0.013535728465494026) + 6984128.517772546*phi_bar_0_1_0_16_1_) =l= 0 ;
c16_39__hi.. 25500*x_0_1_ + 0 + (-9503530.784670252) + (-5889703.8229946215) - ((-0.06407121386607467) + 0.06407121386607467*phi_bar_0_1_0_16_2_) =l= 0 ;
c16_40__hi.. (-11412.284577072603)*x_0_1_ + 83854.68339414929*y_0_1_ + (-2723950.8592935437) - ((-0.01167080453245258) + 1706363.952403836*phi_bar_0_1_0_16_3_) =l= 0 ;
c16_41__hi.. 0 + 0 + 3445146.560526776 - ((-0.014316007616458503) + 3445146.5748427836*phi_bar_0_1_0_17_0_) =l= 0 ;
c16_42__hi.. 36912.284577072605*x_0_1_ + (-62854.683394149288)*y_0_1_ + (-4508033.122910912) - ((-0.019035636440254054) + 5760897.455309037*phi_bar_0_1_0_17_1_) =l= 0 ;
c16_43__hi.. 0 + 21000*y_0_1_ + (-3445146.560526776) + (-1342280.1592098356) - ((-0.019981000033974287) + 0.019981000033974287*phi_bar_0_1_0_17_2_) =l= 0 ;
c16_44__hi.. (-36912.284577072605)*x_0_1_ + 83854.68339414929*y_0_1_ + 3165752.9637010768 - ((-0.013535728465494026) + 2193774.6208142685*phi_bar_0_1_0_17_3_) =l= 0 ;
c16_45__hi.. 0 + 21000*y_0_1_ + (-1065146.5605267764) + (-1342280.1592098356) - ((-0.0100911165330641) + 0.0100911165330641*phi_bar_0_1_0_19_0_) =l= 0 ;
c16_46__hi.. (-25500)*x_0_1_ + 0 + 9503530.784670252 + 5889703.8229946215 - ((-0.06407121386607467) + 9990941.515286976*phi_bar_0_1_0_19_1_) =l= 0 ;
c16_47__hi.. 0 + (-21000)*y_0_1_ + 3445146.560526776 + 1342280.1592098356 - ((-0.019981000033974287) + 4668377.6484711915*phi_bar_0_1_0_19_2_) =l= 0 ;
c16_48__hi.. 25500*x_0_1_ + 0 + (-7123530.784670252) + (-5889703.8229946215) - ((-0.05418133036516448) + 0.05418133036516448*phi_bar_0_1_0_19_3_) =l= 0 ;
c16_49__hi.. 0 + 0 + 6969064.663346292 - ((-0.028959343542354913) + 6969064.6923056357*phi_bar_0_1_0_22_0_) =l= 0 ;
c16_50__hi.. 80412.284577072598*x_0_1_ + 24145.316605850712*y_0_1_ + (-20116049.88390551) - ((-0.08393938472596586) + 5002588.295272011*phi_bar_0_1_0_22_1_) =l= 0 ;
c16_51__hi.. 0 + 19500*y_0_1_ + (-6969064.663346292) + (-1246403.0049805616) - ((-0.03421969364433385) + 0.03421969364433385*phi_bar_0_1_0_22_2_) =l= 0 ;
c16_52__hi.. (-80412.284577072598)*x_0_1_ + (-4645.316605850712)*y_0_1_ + 18869646.878924947 - ((-0.07874588376155984) + 1807597.5527399003*phi_bar_0_1_0_22_3_) =l= 0 ;
c16_53__hi.. 0 + 0 + 2736469.215329747 - ((-0.01137116039640265) + 2736469.2267009076*phi_bar_0_1_0_23_0_) =l= 0 ;
c16_54__hi.. 54912.284577072605*x_0_1_ + 24145.316605850712*y_0_1_ + (-14226346.060910888) - ((-0.059365614551454234) + 3552080.537243753*phi_bar_0_1_0_23_1_) =l= 0 ;
c16_55__hi.. (-25500)*x_0_1_ + 0 + (-2736469.215329747) + 5889703.8229946215 - ((-0.035951276654199019) + 0.035951276654199019*phi_bar_0_1_0_23_2_) =l= 0 ;
c16_56__hi.. (-80412.284577072598)*x_0_1_ + (-24145.316605850712)*y_0_1_ + 20116049.88390551 - ((-0.08393938472596586) + 2943454.978185147*phi_bar_0_1_0_23_3_) =l= 0 ;
c16_57__hi.. 0 + 19500*y_0_1_ + (-4759064.663346292) + (-1246403.0049805616) - ((-0.025036230393488682) + 0.025036230393488682*phi_bar_0_1_0_24_0_) =l= 0 ;
c16_58__hi.. (-25500)*x_0_1_ + 0 + (-526469.2153297474) + 5889703.8229946215 - ((-0.02676781340335385) + 0.02676781340335385*phi_bar_0_1_0_24_1_) =l= 0 ;
c16_59__hi.. 0 + (-19500)*y_0_1_ + 6969064.663346292 + 1246403.0049805616 - ((-0.03421969364433385) + 8104922.1178177288*phi_bar_0_1_0_24_2_) =l= 0 ;
c16_60__hi.. 25500*x_0_1_ + 0 + 2736469.215329747 + (-5889703.8229946215) - ((-0.035951276654199019) + 4186976.984735515*phi_bar_0_1_0_24_3_) =l= 0 ;
c16_61__hi.. 0 + 0 + 2385468.3394149286 - ((-0.009912606710892151) + 2385468.3493275354*phi_bar_0_1_0_26_0_) =l= 0 ;
c16_62__hi.. 78912.284577072598*x_0_1_ + (-23854.683394149288)*y_0_1_ + (-16701527.782510236) - ((-0.069744317862787258) + 5878254.2264981*phi_bar_0_1_0_26_1_) =l= 0 ;
c16_63__hi.. 22500*x_0_1_ + 0 + (-2385468.3394149286) + (-5196797.4908776069) - ((-0.031600944585418358) + 0.031600944585418358*phi_bar_0_1_0_26_2_) =l= 0 ;
c16_64__hi.. (-56412.284577072605)*x_0_1_ + 23854.683394149288*y_0_1_ + 11504730.291632628 - ((-0.048061421795934915) + 1501638.3676357816*phi_bar_0_1_0_26_3_) =l= 0 ;
c16_65__hi.. 0 + 0 + 6312982.7661658088 - ((-0.026233052143123353) + 6312982.7923988607*phi_bar_0_1_0_27_0_) =l= 0 ;
c16_66__hi.. 78912.284577072598*x_0_1_ + (-5854.6833941492878)*y_0_1_ + (-17852053.633261524) - ((-0.07451147436329738) + 4829770.458725182*phi_bar_0_1_0_27_1_) =l= 0 ;
c16_67__hi.. 0 + 18000*y_0_1_ + (-6312982.7661658088) + (-1150525.8507512875) - ((-0.031088759929565449) + 0.031088759929565449*phi_bar_0_1_0_27_2_) =l= 0 ;
c16_68__hi.. (-78912.284577072598)*x_0_1_ + 23854.683394149288*y_0_1_ + 16701527.782510236 - ((-0.069744317862787258) + 1931706.6245058952*phi_bar_0_1_0_27_3_) =l= 0 ;
c16_69__hi.. 0 + 18000*y_0_1_ + (-4512982.7661658088) + (-1150525.8507512875) - ((-0.023609016105347665) + 0.023609016105347665*phi_bar_0_1_0_29_0_) =l= 0 ;
c16_70__hi.. (-22500)*x_0_1_ + 0 + 2385468.3394149286 + 5196797.4908776069 - ((-0.031600944585418358) + 2815536.6062030876*phi_bar_0_1_0_29_1_) =l= 0 ;
c16_71__hi.. 0 + (-18000)*y_0_1_ + 6312982.7661658088 + 1150525.8507512875 - ((-0.031088759929565449) + 7361466.569794639*phi_bar_0_1_0_29_2_) =l= 0 ;
c16_72__hi.. 22500*x_0_1_ + 0 + (-585468.3394149288) + (-5196797.4908776069) - ((-0.024121200761200574) + 694391.44951905787*phi_bar_0_1_0_29_3_) =l= 0 ;
c16_73__hi.. 0 + 0 + 5264499.56204259 - ((-0.02187617115932517) + 5264499.583918761*phi_bar_0_1_0_31_0_) =l= 0 ;
c16_74__hi.. 81912.284577072598*x_0_1_ + (-49354.683394149288)*y_0_1_ + (-15764522.492729593) - ((-0.065905496501069707) + 7534254.202399414*phi_bar_0_1_0_31_1_) =l= 0 ;
c16_75__hi.. 24000*x_0_1_ + 0 + (-5264499.56204259) + (-5543250.6569361137) - ((-0.045010398225486456) + 0.045010398225486456*phi_bar_0_1_0_31_2_) =l= 0 ;
c16_76__hi.. (-57912.284577072605)*x_0_1_ + 49354.683394149288*y_0_1_ + 10221271.835793477 - ((-0.042789794467195268) + 1982875.9669448677*phi_bar_0_1_0_31_3_) =l= 0 ;
c16_77__hi.. 0 + 0 + 5460818.9718048405 - ((-0.022691959433071434) + 5460818.9944968*phi_bar_0_1_0_32_0_) =l= 0 ;
c16_78__hi.. 81912.284577072598*x_0_1_ + (-34354.683394149288)*y_0_1_ + (-16723294.035022331) - ((-0.06986130163067852) + 6660517.729238494*phi_bar_0_1_0_32_1_) =l= 0 ;
c16_79__hi.. 0 + 15000*y_0_1_ + (-5460818.9718048405) + (-958771.5422927397) - ((-0.026738382588439854) + 0.026738382588439854*phi_bar_0_1_0_32_2_) =l= 0 ;
c16_80__hi.. (-81912.284577072598)*x_0_1_ + 49354.683394149288*y_0_1_ + 15764522.492729593 - ((-0.065905496501069707) + 2441615.4409269355*phi_bar_0_1_0_32_3_) =l= 0 ;
c16_81__hi.. 0 + 15000*y_0_1_ + (-3860818.97180484) + (-958771.5422927397) - ((-0.02008972141135737) + 0.02008972141135737*phi_bar_0_1_0_34_0_) =l= 0 ;
c16_82__hi.. (-24000)*x_0_1_ + 0 + 5264499.56204259 + 5543250.6569361137 - ((-0.045010398225486456) + 5723239.0579193486*phi_bar_0_1_0_34_1_) =l= 0 ;
c16_83__hi.. 0 + (-15000)*y_0_1_ + 5460818.9718048405 + 958771.5422927397 - ((-0.026738382588439854) + 6334555.4756599497*phi_bar_0_1_0_34_2_) =l= 0 ;
c16_84__hi.. 24000*x_0_1_ + 0 + (-3664499.5620425907) + (-5543250.6569361137) - ((-0.038361737048403989) + 0.038361737048403989*phi_bar_0_1_0_34_3_) =l= 0 ;
c16_85__hi.. 0 + 0 + 8784499.56204259 - ((-0.036503225748906624) + 8784499.598545815*phi_bar_0_1_0_36_0_) =l= 0 ;
c16_86__hi.. 78912.284577072598*x_0_1_ + (-82354.68339414929)*y_0_1_ + (-12962318.767568551) - ((-0.054337753014219656) + 9285826.471846764*phi_bar_0_1_0_36_1_) =l= 0 ;
c16_87__hi.. 24000*x_0_1_ + 0 + (-8784499.56204259) + (-5543250.6569361137) - ((-0.05963745281506791) + 0.05963745281506791*phi_bar_0_1_0_36_2_) =l= 0 ;
c16_88__hi.. (-54912.284577072605)*x_0_1_ + 82354.68339414929*y_0_1_ + 7419068.110632436 - ((-0.031240609481732698) + 2511207.674380593*phi_bar_0_1_0_36_3_) =l= 0 ;
c16_89__hi.. 0 + 0 + 6839064.663346292 - ((-0.02841913982171696) + 6839064.691765432*phi_bar_0_1_0_37_0_) =l= 0 ;
c16_90__hi.. 78912.284577072598*x_0_1_ + (-62854.683394149288)*y_0_1_ + (-14208721.772549111) - ((-0.05946233095870501) + 8149969.056719601*phi_bar_0_1_0_37_1_) =l= 0 ;
c16_91__hi.. 0 + 19500*y_0_1_ + (-6839064.663346292) + (-1246403.0049805616) - ((-0.033679489923695904) + 0.033679489923695904*phi_bar_0_1_0_37_2_) =l= 0 ;
c16_92__hi.. (-78912.284577072598)*x_0_1_ + 82354.68339414929*y_0_1_ + 12962318.767568551 - ((-0.054337753014219656) + 2969947.1483441014*phi_bar_0_1_0_37_3_) =l= 0 ;
c16_93__hi.. 0 + 19500*y_0_1_ + (-4759064.663346292) + (-1246403.0049805616) - ((-0.025036230393488682) + 0.025036230393488682*phi_bar_0_1_0_39_0_) =l= 0 ;
c16_94__hi.. (-24000)*x_0_1_ + 0 + 8784499.56204259 + 5543250.6569361137 - ((-0.05963745281506791) + 9243239.072546403*phi_bar_0_1_0_39_1_) =l= 0 ;
c16_95__hi.. 0 + (-19500)*y_0_1_ + 6839064.663346292 + 1246403.0049805616 - ((-0.033679489923695904) + 7974922.117277525*phi_bar_0_1_0_39_2_) =l= 0 ;
c16_96__hi.. 24000*x_0_1_ + 0 + (-6704499.56204259) + (-5543250.6569361137) - ((-0.050994193284860684) + 0.050994193284860684*phi_bar_0_1_0_39_3_) =l= 0 ;
c16_97__hi.. 0 + 0 + 2417375.11336586 - ((-0.0027989539542700457) + 2417375.116164814*phi_bar_0_1_1_2_0_) =l= 0 ;
c16_98__hi.. 27892.789769606083*x_0_1_ + 119455.9838220542*y_0_1_ + (-36315802.69457208) - ((-0.042190227124737724) + 0.042190227124737724*phi_bar_0_1_1_2_1_) =l= 0 ;
c16_99__hi.. 0 + 19500*y_0_1_ + (-2417375.11336586) + (-2028937.3299512092) - ((-0.0051707338791317) + 0.0051707338791317*phi_bar_0_1_1_2_2_) =l= 0 ;
c16_100__hi.. (-27892.789769606083)*x_0_1_ + (-99955.9838220542)*y_0_1_ + 34286865.364620879 - ((-0.039819148344053916) + 27810997.741499383*phi_bar_0_1_1_2_3_) =l= 0 ;
c16_101__hi.. 0 + 0 + 12741971.607685782 - ((-0.014753271686855137) + 12741971.622439053*phi_bar_0_1_1_3_0_) =l= 0 ;
c16_102__hi.. 3892.7897696060827*x_0_1_ + 119455.9838220542*y_0_1_ + (-15762845.28304341) - ((-0.01838937084036819) + 0.01838937084036819*phi_bar_0_1_1_3_1_) =l= 0 ;
c16_103__hi.. (-24000)*x_0_1_ + 0 + (-12741971.607685782) + 20552957.411528673 - ((-0.03857826930323784) + 2726474.6363514075*phi_bar_0_1_1_3_2_) =l= 0 ;
c16_104__hi.. (-27892.789769606083)*x_0_1_ + (-119455.9838220542)*y_0_1_ + 36315802.69457208 - ((-0.042190227124737724) + 29729389.489092849*phi_bar_0_1_1_3_3_) =l= 0 ;
c16_105__hi.. 0 + 19500*y_0_1_ + (-337375.11336586048) + (-2028937.3299512092) - ((-0.0027624091666398885) + 0.0027624091666398885*phi_bar_0_1_1_4_0_) =l= 0 ;
c16_106__hi.. (-24000)*x_0_1_ + 0 + (-10661971.607685782) + 20552957.411528673 - ((-0.03616994459074603) + 4806474.6339430828*phi_bar_0_1_1_4_1_) =l= 0 ;
c16_107__hi.. 0 + (-19500)*y_0_1_ + 2417375.11336586 + 2028937.3299512092 - ((-0.0051707338791317) + 4335766.863758985*phi_bar_0_1_1_4_2_) =l= 0 ;
c16_108__hi.. 24000*x_0_1_ + 0 + 12741971.607685782 + (-20552957.411528673) - ((-0.03857826930323784) + 0.03857826930323784*phi_bar_0_1_1_4_3_) =l= 0 ;
c16_109__hi.. 0 + 0 + 2743327.045163234 - ((-0.0031763568833239209) + 2743327.0483395909*phi_bar_0_1_1_7_0_) =l= 0 ;
c16_110__hi.. 29392.789769606083*x_0_1_ + 89455.9838220542*y_0_1_ + (-34478920.486713849) - ((-0.0400303878490238) + 0.0400303878490238*phi_bar_0_1_1_7_1_) =l= 0 ;
c16_111__hi.. 0 + 21000*y_0_1_ + (-2743327.045163234) + (-2185009.4322551484) - ((-0.005730581417790317) + 0.005730581417790317*phi_bar_0_1_1_7_2_) =l= 0 ;
c16_112__hi.. (-29392.789769606083)*x_0_1_ + (-68455.9838220542)*y_0_1_ + 32293911.0544587 - ((-0.0374777128636892) + 25678835.115486037*phi_bar_0_1_1_7_3_) =l= 0 ;
c16_113__hi.. 0 + 0 + 8945598.382205419 - ((-0.010357646948025039) + 8945598.392563065*phi_bar_0_1_1_8_0_) =l= 0 ;
c16_114__hi.. 6892.7897696060827*x_0_1_ + 89455.9838220542*y_0_1_ + (-15210522.913405715) - ((-0.0177153633987602) + 0.0177153633987602*phi_bar_0_1_1_8_1_) =l= 0 ;
c16_115__hi.. (-22500)*x_0_1_ + 0 + (-8945598.382205419) + 19268397.573308133 - ((-0.03269358221338383) + 5556069.9681059029*phi_bar_0_1_1_8_2_) =l= 0 ;
c16_116__hi.. (-29392.789769606083)*x_0_1_ + (-89455.9838220542)*y_0_1_ + 34478920.486713849 - ((-0.0400303878490238) + 27744795.45904744*phi_bar_0_1_1_8_3_) =l= 0 ;
c16_117__hi.. 0 + 21000*y_0_1_ + (-643327.04516323446) + (-2185009.4322551484) - ((-0.0032990997369091619) + 0.0032990997369091619*phi_bar_0_1_1_9_0_) =l= 0 ;
c16_118__hi.. (-22500)*x_0_1_ + 0 + (-6845598.38220542) + 19268397.573308133 - ((-0.03026210053250267) + 7656069.9656744208*phi_bar_0_1_1_9_1_) =l= 0 ;
c16_119__hi.. 0 + (-21000)*y_0_1_ + 2743327.045163234 + 2185009.4322551484 - ((-0.005730581417790317) + 4809287.3919025445*phi_bar_0_1_1_9_2_) =l= 0 ;
c16_120__hi.. 22500*x_0_1_ + 0 + 8945598.382205419 + (-19268397.573308133) - ((-0.03269358221338383) + 0.03269358221338383*phi_bar_0_1_1_9_3_) =l= 0 ;
c16_121__hi.. 0 + 0 + 1859519.317973739 - ((-0.0021530415032846506) + 1859519.3201267805*phi_bar_0_1_1_12_0_) =l= 0 ;
c16_122__hi.. 27892.789769606083*x_0_1_ + 57955.9838220542*y_0_1_ + (-29916846.50011058) - ((-0.034713644818251024) + 0.034713644818251024*phi_bar_0_1_1_12_1_) =l= 0 ;
c16_123__hi.. 0 + 15000*y_0_1_ + (-1859519.317973739) + (-1560721.0230393917) - ((-0.003977487599332076) + 0.003977487599332076*phi_bar_0_1_1_12_2_) =l= 0 ;
c16_124__hi.. (-27892.789769606083)*x_0_1_ + (-42955.9838220542)*y_0_1_ + 28356125.477071188 - ((-0.03289139707639814) + 22203391.094690796*phi_bar_0_1_1_12_3_) =l= 0 ;
c16_125__hi.. 0 + 0 + 6568344.8331661439 - ((-0.0076051476835970805) + 6568344.840771291*phi_bar_0_1_1_13_0_) =l= 0 ;
c16_126__hi.. 2392.7897696060827*x_0_1_ + 57955.9838220542*y_0_1_ + (-8079329.250361364) - ((-0.009421800014437677) + 0.009421800014437677*phi_bar_0_1_1_13_1_) =l= 0 ;
c16_127__hi.. (-25500)*x_0_1_ + 0 + (-6568344.8331661439) + 21837517.249749213 - ((-0.032919207651003708) + 9866879.293053163*phi_bar_0_1_1_13_2_) =l= 0 ;
c16_128__hi.. (-27892.789769606083)*x_0_1_ + (-57955.9838220542)*y_0_1_ + 29916846.50011058 - ((-0.034713644818251024) + 23679077.05437642*phi_bar_0_1_1_13_3_) =l= 0 ;
c16_129__hi.. 0 + 15000*y_0_1_ + (-159519.31797373891) + (-1560721.0230393917) - ((-0.002009145286237808) + 0.002009145286237808*phi_bar_0_1_1_14_0_) =l= 0 ;
c16_130__hi.. (-25500)*x_0_1_ + 0 + (-4868344.8331661439) + 21837517.249749213 - ((-0.030950865337909438) + 11566879.29108482*phi_bar_0_1_1_14_1_) =l= 0 ;
c16_131__hi.. 0 + (-15000)*y_0_1_ + 1859519.317973739 + 1560721.0230393917 - ((-0.003977487599332076) + 3335205.2798146047*phi_bar_0_1_1_14_2_) =l= 0 ;
c16_132__hi.. 25500*x_0_1_ + 0 + 6568344.8331661439 + (-21837517.249749213) - ((-0.032919207651003708) + 0.032919207651003708*phi_bar_0_1_1_14_3_) =l= 0 ;
c16_133__hi.. 0 + 0 + 2883327.045163234 - ((-0.0033384556620493313) + 2883327.0485016899*phi_bar_0_1_1_17_0_) =l= 0 ;
c16_134__hi.. 30892.789769606083*x_0_1_ + 30955.9838220542*y_0_1_ + (-29676668.335080758) - ((-0.034411720533876984) + 0.034411720533876984*phi_bar_0_1_1_17_1_) =l= 0 ;
c16_135__hi.. 0 + 21000*y_0_1_ + (-2883327.045163234) + (-2185009.4322551484) - ((-0.005892680196515727) + 0.005892680196515727*phi_bar_0_1_1_17_2_) =l= 0 ;
c16_136__hi.. (-30892.789769606083)*x_0_1_ + (-9955.9838220542)*y_0_1_ + 27491658.902825609 - ((-0.031868754616584768) + 20890437.762051087*phi_bar_0_1_1_17_3_) =l= 0 ;
c16_137__hi.. 0 + 0 + 3508344.8331661434 - ((-0.004062131520027396) + 3508344.8372282749*phi_bar_0_1_1_18_0_) =l= 0 ;
c16_138__hi.. 5392.7897696060827*x_0_1_ + 30955.9838220542*y_0_1_ + (-7839151.085331542) - ((-0.009112930847253291) + 0.009112930847253291*phi_bar_0_1_1_18_1_) =l= 0 ;
c16_139__hi.. (-25500)*x_0_1_ + 0 + (-3508344.8331661434) + 21837517.249749213 - ((-0.029376191487434023) + 12926879.289510148*phi_bar_0_1_1_18_2_) =l= 0 ;
c16_140__hi.. (-30892.789769606083)*x_0_1_ + (-30955.9838220542)*y_0_1_ + 29676668.335080758 - ((-0.034411720533876984) + 22956398.105602778*phi_bar_0_1_1_18_3_) =l= 0 ;
c16_141__hi.. 0 + 21000*y_0_1_ + (-503327.04516323446) + (-2185009.4322551484) - ((-0.0031370009581837516) + 0.0031370009581837516*phi_bar_0_1_1_19_0_) =l= 0 ;
c16_142__hi.. (-25500)*x_0_1_ + 0 + (-1128344.8331661434) + 21837517.249749213 - ((-0.02662051224910205) + 15306879.286754468*phi_bar_0_1_1_19_1_) =l= 0 ;
c16_143__hi.. 0 + (-21000)*y_0_1_ + 2883327.045163234 + 2185009.4322551484 - ((-0.005892680196515727) + 4949287.392064643*phi_bar_0_1_1_19_2_) =l= 0 ;
c16_144__hi.. 25500*x_0_1_ + 0 + 3508344.8331661434 + (-21837517.249749213) - ((-0.029376191487434023) + 0.029376191487434023*phi_bar_0_1_1_19_3_) =l= 0 ;
c16_145__hi.. 0 + 0 + 6447375.1133658607 - ((-0.0074650830847229309) + 6447375.1208309438*phi_bar_0_1_1_22_0_) =l= 0 ;
c16_146__hi.. 74392.78976960608*x_0_1_ + 117955.9838220542*y_0_1_ + (-75981085.57710495) - ((-0.08813604844415744) + 0.08813604844415744*phi_bar_0_1_1_22_1_) =l= 0 ;
c16_147__hi.. 0 + 19500*y_0_1_ + (-6447375.1133658607) + (-2028937.3299512092) - ((-0.009836863009584586) + 0.009836863009584586*phi_bar_0_1_1_22_2_) =l= 0 ;
c16_148__hi.. (-74392.78976960608)*x_0_1_ + (-98455.9838220542)*y_0_1_ + 73952148.24715374 - ((-0.08576825790371704) + 57633543.714738816*phi_bar_0_1_1_22_3_) =l= 0 ;
c16_149__hi.. 0 + 0 + 13368344.833166143 - ((-0.015478516935974155) + 13368344.84864466*phi_bar_0_1_1_23_0_) =l= 0 ;
c16_150__hi.. 48892.78976960608*x_0_1_ + 117955.9838220542*y_0_1_ + (-54143568.327355735) - ((-0.06283788787902487) + 0.06283788787902487*phi_bar_0_1_1_23_1_) =l= 0 ;
c16_151__hi.. (-25500)*x_0_1_ + 0 + (-13368344.833166143) + 21837517.249749213 - ((-0.040792576903380777) + 3066879.3009265354*phi_bar_0_1_1_23_2_) =l= 0 ;
c16_152__hi.. (-74392.78976960608)*x_0_1_ + (-117955.9838220542)*y_0_1_ + 75981085.57710495 - ((-0.08813604844415744) + 59551935.462329*phi_bar_0_1_1_23_3_) =l= 0 ;
c16_153__hi.. 0 + 19500*y_0_1_ + (-4237375.1133658607) + (-2028937.3299512092) - ((-0.0072780180025620337) + 0.0072780180025620337*phi_bar_0_1_1_24_0_) =l= 0 ;
c16_154__hi.. (-25500)*x_0_1_ + 0 + (-11158344.833166143) + 21837517.249749213 - ((-0.038233731896358238) + 5276879.29836769*phi_bar_0_1_1_24_1_) =l= 0 ;
c16_155__hi.. 0 + (-19500)*y_0_1_ + 6447375.1133658607 + 2028937.3299512092 - ((-0.009836863009584586) + 8365766.868425115*phi_bar_0_1_1_24_2_) =l= 0 ;
c16_156__hi.. 25500*x_0_1_ + 0 + 13368344.833166143 + (-21837517.249749213) - ((-0.040792576903380777) + 0.040792576903380777*phi_bar_0_1_1_24_3_) =l= 0 ;
c16_157__hi.. 0 + 0 + 5831423.1815684866 - ((-0.0067519041140235618) + 5831423.1883203909*phi_bar_0_1_1_27_0_) =l= 0 ;
c16_158__hi.. 72892.78976960608*x_0_1_ + 87955.9838220542*y_0_1_ + (-71575083.692805618) - ((-0.08300536423302683) + 0.08300536423302683*phi_bar_0_1_1_27_1_) =l= 0 ;
c16_159__hi.. 0 + 18000*y_0_1_ + (-5831423.1815684866) + (-1872865.22764727) - ((-0.008941239429280472) + 0.008941239429280472*phi_bar_0_1_1_27_2_) =l= 0 ;
c16_160__hi.. (-72892.78976960608)*x_0_1_ + (-69955.9838220542)*y_0_1_ + 69702218.46515834 - ((-0.080821581697381489) + 53862962.502010524*phi_bar_0_1_1_27_3_) =l= 0 ;
c16_161__hi.. 0 + 0 + 8795598.382205419 - ((-0.010183969685104955) + 8795598.392389388*phi_bar_0_1_1_28_0_) =l= 0 ;
c16_162__hi.. 50392.78976960608*x_0_1_ + 87955.9838220542*y_0_1_ + (-52306686.11949749) - ((-0.060680583868500095) + 0.060680583868500095*phi_bar_0_1_1_28_1_) =l= 0 ;
c16_163__hi.. (-22500)*x_0_1_ + 0 + (-8795598.382205419) + 19268397.573308133 - ((-0.032519904950463745) + 5706069.967932225*phi_bar_0_1_1_28_2_) =l= 0 ;
c16_164__hi.. (-72892.78976960608)*x_0_1_ + (-87955.9838220542)*y_0_1_ + 71575083.692805618 - ((-0.08300536423302683) + 55633785.65363036*phi_bar_0_1_1_28_3_) =l= 0 ;
c16_165__hi.. 0 + 18000*y_0_1_ + (-4031423.181568486) + (-1872865.22764727) - ((-0.006857112274239481) + 0.006857112274239481*phi_bar_0_1_1_29_0_) =l= 0 ;
c16_166__hi.. (-22500)*x_0_1_ + 0 + (-6995598.38220542) + 19268397.573308133 - ((-0.030435777795422756) + 7506069.9658480985*phi_bar_0_1_1_29_1_) =l= 0 ;
c16_167__hi.. 0 + (-18000)*y_0_1_ + 5831423.1815684866 + 1872865.22764727 - ((-0.008941239429280472) + 7602246.339945779*phi_bar_0_1_1_29_2_) =l= 0 ;
c16_168__hi.. 22500*x_0_1_ + 0 + 8795598.382205419 + (-19268397.573308133) - ((-0.032519904950463745) + 0.032519904950463745*phi_bar_0_1_1_29_3_) =l= 0 ;
c16_169__hi.. 0 + 0 + 5059519.3179737395 - ((-0.0058581564455797456) + 5059519.323831896*phi_bar_0_1_1_32_0_) =l= 0 ;
c16_170__hi.. 75892.78976960608*x_0_1_ + 59455.9838220542*y_0_1_ + (-71178833.42547187) - ((-0.08252592699526387) + 0.08252592699526387*phi_bar_0_1_1_32_1_) =l= 0 ;
c16_171__hi.. 0 + 15000*y_0_1_ + (-5059519.3179737395) + (-1560721.0230393917) - ((-0.007682602541627171) + 0.007682602541627171*phi_bar_0_1_1_32_2_) =l= 0 ;
c16_172__hi.. (-75892.78976960608)*x_0_1_ + (-44455.9838220542)*y_0_1_ + 69618112.40243247 - ((-0.080709059758632268) + 53287852.149212636*phi_bar_0_1_1_32_3_) =l= 0 ;
c16_173__hi.. 0 + 0 + 6341971.607685782 - ((-0.007343041802264947) + 6341971.6150288237*phi_bar_0_1_1_33_0_) =l= 0 ;
c16_174__hi.. 51892.78976960608*x_0_1_ + 59455.9838220542*y_0_1_ + (-50625876.013943188) - ((-0.058708464324087155) + 0.058708464324087155*phi_bar_0_1_1_33_1_) =l= 0 ;
c16_175__hi.. (-24000)*x_0_1_ + 0 + (-6341971.607685782) + 20552957.411528673 - ((-0.031168039418647656) + 9126474.628941178*phi_bar_0_1_1_33_2_) =l= 0 ;
c16_176__hi.. (-75892.78976960608)*x_0_1_ + (-59455.9838220542)*y_0_1_ + 71178833.42547187 - ((-0.08252592699526387) + 54763538.108892888*phi_bar_0_1_1_33_3_) =l= 0 ;
c16_177__hi.. 0 + 15000*y_0_1_ + (-3459519.317973739) + (-1560721.0230393917) - ((-0.0058300450704796237) + 0.0058300450704796237*phi_bar_0_1_1_34_0_) =l= 0 ;
c16_178__hi.. (-24000)*x_0_1_ + 0 + (-4741971.607685782) + 20552957.411528673 - ((-0.02931548194750011) + 10726474.627088621*phi_bar_0_1_1_34_1_) =l= 0 ;
c16_179__hi.. 0 + (-15000)*y_0_1_ + 5059519.3179737395 + 1560721.0230393917 - ((-0.007682602541627171) + 6535205.2835197207*phi_bar_0_1_1_34_2_) =l= 0 ;
c16_180__hi.. 24000*x_0_1_ + 0 + 6341971.607685782 + (-20552957.411528673) - ((-0.031168039418647656) + 0.031168039418647656*phi_bar_0_1_1_34_3_) =l= 0 ;
c16_181__hi.. 0 + 0 + 6317375.1133658607 - ((-0.007314562790192191) + 6317375.120680423*phi_bar_0_1_1_37_0_) =l= 0 ;
c16_182__hi.. 72892.78976960608*x_0_1_ + 30955.9838220542*y_0_1_ + (-65644343.805255935) - ((-0.076097893946338868) + 0.076097893946338868*phi_bar_0_1_1_37_1_) =l= 0 ;
c16_183__hi.. 0 + 19500*y_0_1_ + (-6317375.1133658607) + (-2028937.3299512092) - ((-0.009686342715053844) + 0.009686342715053844*phi_bar_0_1_1_37_2_) =l= 0 ;
c16_184__hi.. (-72892.78976960608)*x_0_1_ + (-11455.9838220542)*y_0_1_ + 63615406.47530472 - ((-0.073742432606628577) + 48107787.259264208*phi_bar_0_1_1_37_3_) =l= 0 ;
c16_185__hi.. 0 + 0 + 3301971.607685782 - ((-0.0038231826070846079) + 3301971.6115089646*phi_bar_0_1_1_38_0_) =l= 0 ;
c16_186__hi.. 48892.78976960608*x_0_1_ + 30955.9838220542*y_0_1_ + (-45091386.393727265) - ((-0.0522759935642205) + 0.0522759935642205*phi_bar_0_1_1_38_1_) =l= 0 ;
c16_187__hi.. (-24000)*x_0_1_ + 0 + (-3301971.607685782) + 20552957.411528673 - ((-0.027648180223467315) + 12166474.625421319*phi_bar_0_1_1_38_2_) =l= 0 ;
c16_188__hi.. (-72892.78976960608)*x_0_1_ + (-30955.9838220542)*y_0_1_ + 65644343.805255935 - ((-0.076097893946338868) + 50026179.00684206*phi_bar_0_1_1_38_3_) =l= 0 ;
c16_189__hi.. 0 + 19500*y_0_1_ + (-4237375.1133658607) + (-2028937.3299512092) - ((-0.0072780180025620337) + 0.0072780180025620337*phi_bar_0_1_1_39_0_) =l= 0 ;
c16_190__hi.. (-24000)*x_0_1_ + 0 + (-1221971.6076857818) + 20552957.411528673 - ((-0.025239855510975507) + 14246474.623012993*phi_bar_0_1_1_39_1_) =l= 0 ;
c16_191__hi.. 0 + (-19500)*y_0_1_ + 6317375.1133658607 + 2028937.3299512092 - ((-0.009686342715053844) + 8235766.8682745937*phi_bar_0_1_1_39_2_) =l= 0 ;
c16_192__hi.. 24000*x_0_1_ + 0 + 3301971.607685782 + (-20552957.411528673) - ((-0.027648180223467315) + 0.027648180223467315*phi_bar_0_1_1_39_3_) =l= 0 ;
c16_193__hi.. 0 + 0 + 2738149.7271228046 - ((-0.003361897050245996) + 2738149.7304847017*phi_bar_0_1_2_2_0_) =l= 0 ;
c16_194__hi.. 31594.035312955439*x_0_1_ + 112437.6047667248*y_0_1_ + (-34502547.501127519) - ((-0.04250558491477374) + 0.04250558491477374*phi_bar_0_1_2_2_1_) =l= 0 ;
c16_195__hi.. 0 + 19500*y_0_1_ + (-2738149.7271228046) + (-1547775.4093157928) - ((-0.0052861959749211027) + 0.0052861959749211027*phi_bar_0_1_2_2_2_) =l= 0 ;
c16_196__hi.. (-31594.035312955439)*x_0_1_ + (-92937.6047667248)*y_0_1_ + 32954772.091811724 - ((-0.04058235280361705) + 25734565.672414444*phi_bar_0_1_2_2_3_) =l= 0 ;
c16_197__hi.. 0 + 0 + 11993344.508450646 - ((-0.014725414438133059) + 11993344.523176061*phi_bar_0_1_2_3_0_) =l= 0 ;
c16_198__hi.. 7594.0353129554387*x_0_1_ + 112437.6047667248*y_0_1_ + (-15072530.738451552) - ((-0.018644400981742693) + 0.018644400981742693*phi_bar_0_1_2_3_1_) =l= 0 ;
c16_199__hi.. (-24000)*x_0_1_ + 0 + (-11993344.508450646) + 19430016.762675967 - ((-0.03861103359256844) + 2352161.086766602*phi_bar_0_1_2_3_2_) =l= 0 ;
c16_200__hi.. (-31594.035312955439)*x_0_1_ + (-112437.6047667248)*y_0_1_ + 34502547.501127519 - ((-0.04250558491477374) + 27171795.498924654*phi_bar_0_1_2_3_3_) =l= 0 ;
c16_201__hi.. 0 + 19500*y_0_1_ + (-658149.7271228047) + (-1547775.4093157928) - ((-0.0027323743941489237) + 0.0027323743941489237*phi_bar_0_1_2_4_0_) =l= 0 ;
c16_202__hi.. (-24000)*x_0_1_ + 0 + (-9913344.508450646) + 19430016.762675967 - ((-0.03605721201179627) + 4432161.0842127809*phi_bar_0_1_2_4_1_) =l= 0 ;
c16_203__hi.. 0 + (-19500)*y_0_1_ + 2738149.7271228046 + 1547775.4093157928 - ((-0.0052861959749211027) + 4175379.5569959744*phi_bar_0_1_2_4_2_) =l= 0 ;
c16_204__hi.. 24000*x_0_1_ + 0 + 11993344.508450646 + (-19430016.762675967) - ((-0.03861103359256844) + 0.03861103359256844*phi_bar_0_1_2_4_3_) =l= 0 ;
c16_205__hi.. 0 + 0 + 3088776.6292091743 - ((-0.0037923963528168924) + 3088776.6330015706*phi_bar_0_1_2_7_0_) =l= 0 ;
c16_206__hi.. 33094.03531295544*x_0_1_ + 82437.6047667248*y_0_1_ + (-33335730.611385856) - ((-0.041038639441449969) + 0.041038639441449969*phi_bar_0_1_2_7_1_) =l= 0 ;
c16_207__hi.. 0 + 21000*y_0_1_ + (-3088776.6292091743) + (-1666835.0561862385) - ((-0.0058647182716977777) + 0.0058647182716977777*phi_bar_0_1_2_7_2_) =l= 0 ;
c16_208__hi.. (-33094.03531295544)*x_0_1_ + (-61437.604766724806)*y_0_1_ + 31668895.555199616 - ((-0.03896871373557023) + 24309480.820678964*phi_bar_0_1_2_7_3_) =l= 0 ;
c16_209__hi.. 0 + 0 + 8243760.4766724808 - ((-0.01012167952502064) + 8243760.4867941607*phi_bar_0_1_2_8_0_) =l= 0 ;
c16_210__hi.. 10594.035312955439*x_0_1_ + 82437.6047667248*y_0_1_ + (-15120089.896377135) - ((-0.01866647794672371) + 0.01866647794672371*phi_bar_0_1_2_8_1_) =l= 0 ;
c16_211__hi.. (-22500)*x_0_1_ + 0 + (-8243760.4766724808) + 18215640.71500872 - ((-0.032514447482303817) + 5205151.015160293*phi_bar_0_1_2_8_2_) =l= 0 ;
c16_212__hi.. (-33094.03531295544)*x_0_1_ + (-82437.6047667248)*y_0_1_ + 33335730.611385856 - ((-0.041038639441449969) + 25857266.787688714*phi_bar_0_1_2_8_3_) =l= 0 ;
c16_213__hi.. 0 + 21000*y_0_1_ + (-988776.6292091743) + (-1666835.0561862385) - ((-0.003286340714187404) + 0.003286340714187404*phi_bar_0_1_2_9_0_) =l= 0 ;
c16_214__hi.. (-22500)*x_0_1_ + 0 + (-6143760.4766724808) + 18215640.71500872 - ((-0.029936069924793446) + 7305151.0125819156*phi_bar_0_1_2_9_1_) =l= 0 ;
c16_215__hi.. 0 + (-21000)*y_0_1_ + 3088776.6292091743 + 1666835.0561862385 - ((-0.0058647182716977777) + 4636562.6000137115*phi_bar_0_1_2_9_2_) =l= 0 ;
c16_216__hi.. 22500*x_0_1_ + 0 + 8243760.4766724808 + (-18215640.71500872) - ((-0.032514447482303817) + 0.032514447482303817*phi_bar_0_1_2_9_3_) =l= 0 ;
c16_217__hi.. 0 + 0 + 2106269.020863696 - ((-0.0025860746540353817) + 2106269.0234497706*phi_bar_0_1_2_12_0_) =l= 0 ;
c16_218__hi.. 31594.035312955439*x_0_1_ + 50937.604766724806*y_0_1_ + (-29621101.979439247) - ((-0.036442349015697928) + 0.036442349015697928*phi_bar_0_1_2_12_1_) =l= 0 ;
c16_219__hi.. 0 + 15000*y_0_1_ + (-2106269.020863696) + (-1190596.468704456) - ((-0.004066304596093156) + 0.004066304596093156*phi_bar_0_1_2_12_2_) =l= 0 ;
c16_220__hi.. (-31594.035312955439)*x_0_1_ + (-35937.604766724806)*y_0_1_ + 28430505.510734793 - ((-0.034965692696957505) + 21533432.33338971*phi_bar_0_1_2_12_3_) =l= 0 ;
c16_221__hi.. 0 + 0 + 5772928.540228811 - ((-0.007087994947255754) + 5772928.547316806*phi_bar_0_1_2_13_0_) =l= 0 ;
c16_222__hi.. 6094.0353129554387*x_0_1_ + 50937.604766724806*y_0_1_ + (-8976709.169096034) - ((-0.011084580196687942) + 0.011084580196687942*phi_bar_0_1_2_13_1_) =l= 0 ;
c16_223__hi.. (-25500)*x_0_1_ + 0 + (-5772928.540228811) + 20644392.810343217 - ((-0.03246646529884335) + 9469171.146131759*phi_bar_0_1_2_13_2_) =l= 0 ;
c16_224__hi.. (-31594.035312955439)*x_0_1_ + (-50937.604766724806)*y_0_1_ + 29621101.979439247 - ((-0.036442349015697928) + 22638993.738394808*phi_bar_0_1_2_13_3_) =l= 0 ;
c16_225__hi.. 0 + 15000*y_0_1_ + (-406269.020863696) + (-1190596.468704456) - ((-0.0019790465733466635) + 0.0019790465733466635*phi_bar_0_1_2_14_0_) =l= 0 ;
c16_226__hi.. (-25500)*x_0_1_ + 0 + (-4072928.5402288106) + 20644392.810343217 - ((-0.030379207276096862) + 11169171.144044502*phi_bar_0_1_2_14_1_) =l= 0 ;
c16_227__hi.. 0 + (-15000)*y_0_1_ + 2106269.020863696 + 1190596.468704456 - ((-0.004066304596093156) + 3211830.4284584424*phi_bar_0_1_2_14_2_) =l= 0 ;
c16_228__hi.. 25500*x_0_1_ + 0 + 5772928.540228811 + (-20644392.810343217) - ((-0.03246646529884335) + 0.03246646529884335*phi_bar_0_1_2_14_3_) =l= 0 ;
c16_229__hi.. 0 + 0 + 3228776.6292091743 - ((-0.00396428818998425) + 3228776.6331734625*phi_bar_0_1_2_17_0_) =l= 0 ;
c16_230__hi.. 34594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-29906780.431105725) - ((-0.036771161848044458) + 0.036771161848044458*phi_bar_0_1_2_17_1_) =l= 0 ;
c16_231__hi.. 0 + 21000*y_0_1_ + (-3228776.6292091743) + (-1666835.0561862385) - ((-0.006036610108865135) + 0.006036610108865135*phi_bar_0_1_2_17_2_) =l= 0 ;
c16_232__hi.. (-34594.03531295544)*x_0_1_ + (-2937.6047667248058)*y_0_1_ + 28239945.374919489 - ((-0.034715599464883194) + 20894385.439952824*phi_bar_0_1_2_17_3_) =l= 0 ;
c16_233__hi.. 0 + 0 + 2712928.5402288106 - ((-0.003330930506312068) + 2712928.543559741*phi_bar_0_1_2_18_0_) =l= 0 ;
c16_234__hi.. 9094.035312955438*x_0_1_ + 23937.604766724806*y_0_1_ + (-9262387.620762506) - ((-0.011403788799635115) + 0.011403788799635115*phi_bar_0_1_2_18_1_) =l= 0 ;
c16_235__hi.. (-25500)*x_0_1_ + 0 + (-2712928.5402288106) + 20644392.810343217 - ((-0.02870940085789967) + 12529171.142374694*phi_bar_0_1_2_18_2_) =l= 0 ;
c16_236__hi.. (-34594.03531295544)*x_0_1_ + (-23937.604766724806)*y_0_1_ + 29906780.431105725 - ((-0.036771161848044458) + 22442171.4069482*phi_bar_0_1_2_18_3_) =l= 0 ;
c16_237__hi.. 0 + 21000*y_0_1_ + (-848776.6292091743) + (-1666835.0561862385) - ((-0.0031144488770200457) + 0.0031144488770200457*phi_bar_0_1_2_19_0_) =l= 0 ;
c16_238__hi.. (-25500)*x_0_1_ + 0 + (-332928.54022881074) + 20644392.810343217 - ((-0.025787239626054583) + 14909171.139452534*phi_bar_0_1_2_19_1_) =l= 0 ;
c16_239__hi.. 0 + (-21000)*y_0_1_ + 3228776.6292091743 + 1666835.0561862385 - ((-0.006036610108865135) + 4776562.6001856038*phi_bar_0_1_2_19_2_) =l= 0 ;
c16_240__hi.. 25500*x_0_1_ + 0 + 2712928.5402288106 + (-20644392.810343217) - ((-0.02870940085789967) + 0.02870940085789967*phi_bar_0_1_2_19_3_) =l= 0 ;
c16_241__hi.. 0 + 0 + 6768149.727122804 - ((-0.008309926362992091) + 6768149.73543273*phi_bar_0_1_2_22_0_) =l= 0 ;
c16_242__hi.. 78094.03531295544*x_0_1_ + 110937.6047667248*y_0_1_ + (-72029145.331941769) - ((-0.088603873984625839) + 0.088603873984625839*phi_bar_0_1_2_22_1_) =l= 0 ;
c16_243__hi.. 0 + 19500*y_0_1_ + (-6768149.727122804) + (-1547775.4093157928) - ((-0.010234225287667199) + 0.010234225287667199*phi_bar_0_1_2_22_2_) =l= 0 ;
c16_244__hi.. (-78094.03531295544)*x_0_1_ + (-91437.6047667248)*y_0_1_ + 70481369.92262597 - ((-0.086684584024292188) + 53418426.59408838*phi_bar_0_1_2_22_3_) =l= 0 ;
c16_245__hi.. 0 + 0 + 12572928.54022881 - ((-0.015437027038241725) + 12572928.555665838*phi_bar_0_1_2_23_0_) =l= 0 ;
c16_246__hi.. 52594.03531295544*x_0_1_ + 110937.6047667248*y_0_1_ + (-51384752.52159854) - ((-0.06324088030340044) + 0.06324088030340044*phi_bar_0_1_2_23_1_) =l= 0 ;
c16_247__hi.. (-25500)*x_0_1_ + 0 + (-12572928.54022881) + 20644392.810343217 - ((-0.04081549738982932) + 2669171.154480792*phi_bar_0_1_2_23_2_) =l= 0 ;
c16_248__hi.. (-78094.03531295544)*x_0_1_ + (-110937.6047667248)*y_0_1_ + 72029145.331941769 - ((-0.088603873984625839) + 54855656.420594655*phi_bar_0_1_2_23_3_) =l= 0 ;
c16_249__hi.. 0 + 19500*y_0_1_ + (-4558149.727122804) + (-1547775.4093157928) - ((-0.0075207898580967585) + 0.0075207898580967585*phi_bar_0_1_2_24_0_) =l= 0 ;
c16_250__hi.. (-25500)*x_0_1_ + 0 + (-10362928.54022881) + 20644392.810343217 - ((-0.038102061960258886) + 4879171.151767357*phi_bar_0_1_2_24_1_) =l= 0 ;
c16_251__hi.. 0 + (-19500)*y_0_1_ + 6768149.727122804 + 1547775.4093157928 - ((-0.010234225287667199) + 8205379.561944004*phi_bar_0_1_2_24_2_) =l= 0 ;
c16_252__hi.. 25500*x_0_1_ + 0 + 12572928.54022881 + (-20644392.810343217) - ((-0.04081549738982932) + 0.04081549738982932*phi_bar_0_1_2_24_3_) =l= 0 ;
c16_253__hi.. 0 + 0 + 6127522.825036435 - ((-0.0075233653977173839) + 6127522.8325598007*phi_bar_0_1_2_27_0_) =l= 0 ;
c16_254__hi.. 76594.03531295544*x_0_1_ + 80937.6047667248*y_0_1_ + (-68433576.34686559) - ((-0.08415948401154924) + 0.08415948401154924*phi_bar_0_1_2_27_1_) =l= 0 ;
c16_255__hi.. 0 + 18000*y_0_1_ + (-6127522.825036435) + (-1428715.7624453472) - ((-0.009299641328186713) + 0.009299641328186713*phi_bar_0_1_2_27_2_) =l= 0 ;
c16_256__hi.. (-76594.03531295544)*x_0_1_ + (-62937.604766724806)*y_0_1_ + 67004860.584420256 - ((-0.08239020797895485) + 50421265.82580208*phi_bar_0_1_2_27_3_) =l= 0 ;
c16_257__hi.. 0 + 0 + 8093760.4766724808 - ((-0.009937509699484183) + 8093760.4866099907*phi_bar_0_1_2_28_0_) =l= 0 ;
c16_258__hi.. 54094.03531295544*x_0_1_ + 80937.6047667248*y_0_1_ + (-50217935.63185688) - ((-0.061777049417342647) + 0.061777049417342647*phi_bar_0_1_2_28_1_) =l= 0 ;
c16_259__hi.. (-22500)*x_0_1_ + 0 + (-8093760.4766724808) + 18215640.71500872 - ((-0.03233027765676736) + 5355151.014976123*phi_bar_0_1_2_28_2_) =l= 0 ;
c16_260__hi.. (-76594.03531295544)*x_0_1_ + (-80937.6047667248)*y_0_1_ + 68433576.34686559 - ((-0.08415948401154924) + 51747939.511805475*phi_bar_0_1_2_28_3_) =l= 0 ;
c16_261__hi.. 0 + 18000*y_0_1_ + (-4327522.825036435) + (-1428715.7624453472) - ((-0.0070896034217492509) + 0.0070896034217492509*phi_bar_0_1_2_29_0_) =l= 0 ;
c16_262__hi.. (-22500)*x_0_1_ + 0 + (-6293760.4766724808) + 18215640.71500872 - ((-0.030120239750329899) + 7155151.0127660856*phi_bar_0_1_2_29_1_) =l= 0 ;
c16_263__hi.. 0 + (-18000)*y_0_1_ + 6127522.825036435 + 1428715.7624453472 - ((-0.009299641328186713) + 7454196.518570207*phi_bar_0_1_2_29_2_) =l= 0 ;
c16_264__hi.. 22500*x_0_1_ + 0 + 8093760.4766724808 + (-18215640.71500872) - ((-0.03233027765676736) + 0.03233027765676736*phi_bar_0_1_2_29_3_) =l= 0 ;
c16_265__hi.. 0 + 0 + 5306269.020863696 - ((-0.0065150309321464267) + 5306269.0273787268*phi_bar_0_1_2_32_0_) =l= 0 ;
c16_266__hi.. 79594.03531295544*x_0_1_ + 52437.604766724806*y_0_1_ + (-68600195.15166163) - ((-0.084344267230853379) + 0.084344267230853379*phi_bar_0_1_2_32_1_) =l= 0 ;
c16_267__hi.. 0 + 15000*y_0_1_ + (-5306269.020863696) + (-1190596.468704456) - ((-0.0079952608742042009) + 0.0079952608742042009*phi_bar_0_1_2_32_2_) =l= 0 ;
c16_268__hi.. (-79594.03531295544)*x_0_1_ + (-37437.604766724806)*y_0_1_ + 67409598.68295717 - ((-0.08287342281058983) + 50334999.63486271*phi_bar_0_1_2_32_3_) =l= 0 ;
c16_269__hi.. 0 + 0 + 5593344.508450646 - ((-0.006867501881910969) + 5593344.5153181478*phi_bar_0_1_2_33_0_) =l= 0 ;
c16_270__hi.. 55594.03531295544*x_0_1_ + 52437.604766724806*y_0_1_ + (-49170178.38898566) - ((-0.06046491929847268) + 0.06046491929847268*phi_bar_0_1_2_33_1_) =l= 0 ;
c16_271__hi.. (-24000)*x_0_1_ + 0 + (-5593344.508450646) + 19430016.762675967 - ((-0.030753121036346358) + 8752161.078908689*phi_bar_0_1_2_33_2_) =l= 0 ;
c16_272__hi.. (-79594.03531295544)*x_0_1_ + (-52437.604766724806)*y_0_1_ + 68600195.15166163 - ((-0.084344267230853379) + 51440561.039862007*phi_bar_0_1_2_33_3_) =l= 0 ;
c16_273__hi.. 0 + 15000*y_0_1_ + (-3706269.020863696) + (-1190596.468704456) - ((-0.006030782735148677) + 0.006030782735148677*phi_bar_0_1_2_34_0_) =l= 0 ;
c16_274__hi.. (-24000)*x_0_1_ + 0 + (-3993344.5084506455) + 19430016.762675967 - ((-0.028788642897290839) + 10352161.076944211*phi_bar_0_1_2_34_1_) =l= 0 ;
c16_275__hi.. 0 + (-15000)*y_0_1_ + 5306269.020863696 + 1190596.468704456 - ((-0.0079952608742042009) + 6411830.4323873986*phi_bar_0_1_2_34_2_) =l= 0 ;
c16_276__hi.. 24000*x_0_1_ + 0 + 5593344.508450646 + (-19430016.762675967) - ((-0.030753121036346358) + 0.030753121036346358*phi_bar_0_1_2_34_3_) =l= 0 ;
c16_277__hi.. 0 + 0 + 6638149.727122804 - ((-0.008150312514193831) + 6638149.735273116*phi_bar_0_1_2_37_0_) =l= 0 ;
c16_278__hi.. 76594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-63909309.765788667) - ((-0.07856630393872259) + 0.07856630393872259*phi_bar_0_1_2_37_1_) =l= 0 ;
c16_279__hi.. 0 + 19500*y_0_1_ + (-6638149.727122804) + (-1547775.4093157928) - ((-0.010074611438868938) + 0.010074611438868938*phi_bar_0_1_2_37_2_) =l= 0 ;
c16_280__hi.. (-76594.03531295544)*x_0_1_ + (-4437.6047667248058)*y_0_1_ + 62361534.35647288 - ((-0.07666161911964396) + 46109576.34631256*phi_bar_0_1_2_37_3_) =l= 0 ;
c16_281__hi.. 0 + 0 + 2553344.5084506455 - ((-0.0031349934177054757) + 2553344.5115856389*phi_bar_0_1_2_38_0_) =l= 0 ;
c16_282__hi.. 52594.03531295544*x_0_1_ + 23937.604766724806*y_0_1_ + (-44479293.003112696) - ((-0.05468257294604139) + 0.05468257294604139*phi_bar_0_1_2_38_1_) =l= 0 ;
c16_283__hi.. (-24000)*x_0_1_ + 0 + (-2553344.5084506455) + 19430016.762675967 - ((-0.027020612572140865) + 11792161.075176181*phi_bar_0_1_2_38_2_) =l= 0 ;
c16_284__hi.. (-76594.03531295544)*x_0_1_ + (-23937.604766724806)*y_0_1_ + 63909309.765788667 - ((-0.07856630393872259) + 47546806.17280422*phi_bar_0_1_2_38_3_) =l= 0 ;
c16_285__hi.. 0 + 19500*y_0_1_ + (-4558149.727122804) + (-1547775.4093157928) - ((-0.0075207898580967585) + 0.0075207898580967585*phi_bar_0_1_2_39_0_) =l= 0 ;
c16_286__hi.. (-24000)*x_0_1_ + 0 + (-473344.50845064566) + 19430016.762675967 - ((-0.024466790991368684) + 13872161.072622359*phi_bar_0_1_2_39_1_) =l= 0 ;
c16_287__hi.. 0 + (-19500)*y_0_1_ + 6638149.727122804 + 1547775.4093157928 - ((-0.010074611438868938) + 8075379.56178439*phi_bar_0_1_2_39_2_) =l= 0 ;
c16_288__hi.. 24000*x_0_1_ + 0 + 2553344.5084506455 + (-19430016.762675967) - ((-0.027020612572140865) + 0.027020612572140865*phi_bar_0_1_2_39_3_) =l= 0 ;
c16_289__hi.. 0 + 0 + 2846186.7206468782 - ((-0.011716984746812445) + 2846186.7323638629*phi_bar_0_2_0_2_0_) =l= 0 ;
c16_290__hi.. 32840.616007463977*x_0_2_ + 25685.740314373819*y_0_2_ + (-9419301.651616245) - ((-0.03894836666393861) + 4355471.3259674255*phi_bar_0_2_0_2_1_) =l= 0 ;
c16_291__hi.. 0 + 19500*y_0_2_ + (-2846186.7206468782) + (-1385719.9190296829) - ((-0.017501896972615286) + 0.017501896972615286*phi_bar_0_2_0_2_2_) =l= 0 ;
c16_292__hi.. (-32840.616007463977)*x_0_2_ + (-6185.740314373819)*y_0_2_ + 8033581.7325865626 - ((-0.03320966727568545) + 2524017.204128627*phi_bar_0_2_0_2_3_) =l= 0 ;
c16_293__hi.. 0 + 0 + 2739812.300199874 - ((-0.011279069885926127) + 2739812.311478944*phi_bar_0_2_0_3_0_) =l= 0 ;
c16_294__hi.. 8840.616007463979*x_0_2_ + 25685.740314373819*y_0_2_ + (-3869583.2013164349) - ((-0.016041861850585187) + 2084793.747290981*phi_bar_0_2_0_3_1_) =l= 0 ;
c16_295__hi.. (-24000)*x_0_2_ + 0 + (-2739812.300199874) + 5549718.4502998106 - ((-0.0342245687147405) + 0.0342245687147405*phi_bar_0_2_0_3_2_) =l= 0 ;
c16_296__hi.. (-32840.616007463977)*x_0_2_ + (-25685.740314373819)*y_0_2_ + 9419301.651616245 - ((-0.03894836666393861) + 4540160.3441681908*phi_bar_0_2_0_3_3_) =l= 0 ;
c16_297__hi.. 0 + 19500*y_0_2_ + (-766186.7206468781) + (-1385719.9190296829) - ((-0.008939096754142337) + 181545.35399135348*phi_bar_0_2_0_4_0_) =l= 0 ;
c16_298__hi.. (-24000)*x_0_2_ + 0 + (-659812.3001998742) + 5549718.4502998106 - ((-0.025661768496267556) + 717356.5696919529*phi_bar_0_2_0_4_1_) =l= 0 ;
c16_299__hi.. 0 + (-19500)*y_0_2_ + 2846186.7206468782 + 1385719.9190296829 - ((-0.017501896972615286) + 4862329.87244964*phi_bar_0_2_0_4_2_) =l= 0 ;
c16_300__hi.. 24000*x_0_2_ + 0 + 2739812.300199874 + (-5549718.4502998106) - ((-0.0342245687147405) + 5010489.890194385*phi_bar_0_2_0_4_3_) =l= 0 ;
c16_301__hi.. 0 + 0 + 2531425.9685626179 - ((-0.010421199440700035) + 2531425.978983817*phi_bar_0_2_0_6_0_) =l= 0 ;
c16_302__hi.. 34340.616007463977*x_0_2_ + (-25314.25968562618)*y_0_2_ + (-6141968.4972977359) - ((-0.025460461408459367) + 5866310.2565321345*phi_bar_0_2_0_6_1_) =l= 0 ;
c16_303__hi.. 22500*x_0_2_ + 0 + (-2531425.9685626179) + (-5202861.047156072) - ((-0.031932604592713514) + 0.031932604592713514*phi_bar_0_2_0_6_2_) =l= 0 ;
c16_304__hi.. (-11840.616007463979)*x_0_2_ + 25314.25968562618*y_0_2_ + 939107.45014166366 - ((-0.003981101226951172) + 1909753.2955890163*phi_bar_0_2_0_6_3_) =l= 0 ;
c16_305__hi.. 0 + 0 + 3205124.1606966383 - ((-0.013194633588195236) + 3205124.1738912719*phi_bar_0_2_0_7_0_) =l= 0 ;
c16_306__hi.. 34340.616007463977*x_0_2_ + (-4314.2596856261807)*y_0_2_ + (-7634282.2562527787) - ((-0.031570767821019786) + 3695079.1949338187*phi_bar_0_2_0_7_1_) =l= 0 ;
c16_307__hi.. 0 + 21000*y_0_2_ + (-3205124.1606966383) + (-1492313.758955043) - ((-0.019424539062136755) + 0.019424539062136755*phi_bar_0_2_0_7_2_) =l= 0 ;
c16_308__hi.. (-34340.616007463977)*x_0_2_ + 25314.25968562618*y_0_2_ + 6141968.4972977359 - ((-0.025460461408459367) + 3200849.1085340567*phi_bar_0_2_0_7_3_) =l= 0 ;
c16_309__hi.. 0 + 21000*y_0_2_ + (-1105124.160696638) + (-1492313.758955043) - ((-0.01077940422617849) + 0.01077940422617849*phi_bar_0_2_0_9_0_) =l= 0 ;
c16_310__hi.. (-22500)*x_0_2_ + 0 + 2531425.9685626179 + 5202861.047156072 - ((-0.031932604592713514) + 3822521.7919609016*phi_bar_0_2_0_9_1_) =l= 0 ;
c16_311__hi.. 0 + (-21000)*y_0_2_ + 3205124.1606966383 + 1492313.758955043 - ((-0.019424539062136755) + 5376355.2478298005*phi_bar_0_2_0_9_2_) =l= 0 ;
c16_312__hi.. 22500*x_0_2_ + 0 + (-431425.96856261807) + (-5202861.047156072) - ((-0.02328746975675525) + 1697334.2632591727*phi_bar_0_2_0_9_3_) =l= 0 ;
c16_313__hi.. 0 + 0 + 5758949.4310376346 - ((-0.023708044926088318) + 5758949.454745679*phi_bar_0_2_0_11_0_) =l= 0 ;
c16_314__hi.. 32840.616007463977*x_0_2_ + (-50814.25968562618)*y_0_2_ + (-3983015.8154228749) - ((-0.016646078137047379) + 8360887.7684140289*phi_bar_0_2_0_11_1_) =l= 0 ;
c16_315__hi.. 25500*x_0_2_ + 0 + (-5758949.4310376346) + (-5896575.853443549) - ((-0.04808763743170359) + 0.04808763743170359*phi_bar_0_2_0_11_2_) =l= 0 ;
c16_316__hi.. (-7340.616007463979)*x_0_2_ + 50814.25968562618*y_0_2_ + (-1913560.0380206741) - ((-0.008088971789001017) + 2890876.073471851*phi_bar_0_2_0_11_3_) =l= 0 ;
c16_317__hi.. 0 + 0 + 2189374.4004975986 - ((-0.009013065189855727) + 2189374.4095106637*phi_bar_0_2_0_12_0_) =l= 0 ;
c16_318__hi.. 32840.616007463977*x_0_2_ + (-35814.25968562618)*y_0_2_ + (-5048954.214676477) - ((-0.020985225240765626) + 6810008.438675588*phi_bar_0_2_0_12_1_) =l= 0 ;
c16_319__hi.. 0 + 15000*y_0_2_ + (-2189374.4004975986) + (-1065938.3992536021) - ((-0.013462997671242524) + 0.013462997671242524*phi_bar_0_2_0_12_2_) =l= 0 ;
c16_320__hi.. (-32840.616007463977)*x_0_2_ + 50814.25968562618*y_0_2_ + 3983015.8154228749 - ((-0.016646078137047379) + 4354117.979023394*phi_bar_0_2_0_12_3_) =l= 0 ;
c16_321__hi.. 0 + 15000*y_0_2_ + (-489374.40049759863) + (-1065938.3992536021) - ((-0.0064645551849905987) + 239650.27188936833*phi_bar_0_2_0_14_0_) =l= 0 ;
c16_322__hi.. (-25500)*x_0_2_ + 0 + 5758949.4310376346 + 5896575.853443549 - ((-0.04808763743170359) + 7222191.3761197086*phi_bar_0_2_0_14_1_) =l= 0 ;
c16_323__hi.. 0 + (-15000)*y_0_2_ + 2189374.4004975986 + 1065938.3992536021 - ((-0.013462997671242524) + 3740253.7480381839*phi_bar_0_2_0_14_2_) =l= 0 ;
c16_324__hi.. 25500*x_0_2_ + 0 + (-4058949.431037634) + (-5896575.853443549) - ((-0.041089194945451664) + 0.041089194945451664*phi_bar_0_2_0_14_3_) =l= 0 ;
c16_325__hi.. 0 + 0 + 9498949.431037634 - ((-0.039104618395842554) + 9498949.470142252*phi_bar_0_2_0_16_0_) =l= 0 ;
c16_326__hi.. 35840.616007463977*x_0_2_ + (-83814.25968562618)*y_0_2_ + (-2331666.1433524266) - ((-0.009974105897246496) + 12056656.99118399*phi_bar_0_2_0_16_1_) =l= 0 ;
c16_327__hi.. 25500*x_0_2_ + 0 + (-9498949.431037634) + (-5896575.853443549) - ((-0.06348421090145782) + 0.06348421090145782*phi_bar_0_2_0_16_2_) =l= 0 ;
c16_328__hi.. (-10340.616007463979)*x_0_2_ + 83814.25968562618*y_0_2_ + (-3564909.7100911224) - ((-0.015023430716558962) + 4666876.4509643735*phi_bar_0_2_0_16_3_) =l= 0 ;
c16_329__hi.. 0 + 0 + 3345124.1606966383 - ((-0.013770975910592452) + 3345124.1744676144*phi_bar_0_2_0_17_0_) =l= 0 ;
c16_330__hi.. 35840.616007463977*x_0_2_ + (-62814.25968562618)*y_0_2_ + (-3823979.9023074694) - ((-0.016040018062688344) + 9885425.92954128*phi_bar_0_2_0_17_1_) =l= 0 ;
c16_331__hi.. 0 + 21000*y_0_2_ + (-3345124.1606966383) + (-1492313.758955043) - ((-0.020000881384533972) + 0.020000881384533972*phi_bar_0_2_0_17_2_) =l= 0 ;
c16_332__hi.. (-35840.616007463977)*x_0_2_ + 83814.25968562618*y_0_2_ + 2331666.1433524266 - ((-0.009974105897246496) + 6130118.342909486*phi_bar_0_2_0_17_3_) =l= 0 ;
c16_333__hi.. 0 + 21000*y_0_2_ + (-965124.1606966379) + (-1492313.758955043) - ((-0.010203061903781273) + 55510.381797800117*phi_bar_0_2_0_19_0_) =l= 0 ;
c16_334__hi.. (-25500)*x_0_2_ + 0 + 9498949.431037634 + 5896575.853443549 - ((-0.06348421090145782) + 10962191.391516281*phi_bar_0_2_0_19_1_) =l= 0 ;
c16_335__hi.. 0 + (-21000)*y_0_2_ + 3345124.1606966383 + 1492313.758955043 - ((-0.020000881384533972) + 5516355.2484061429*phi_bar_0_2_0_19_2_) =l= 0 ;
c16_336__hi.. 25500*x_0_2_ + 0 + (-7118949.4310376346) + (-5896575.853443549) - ((-0.053686391420705137) + 0.053686391420705137*phi_bar_0_2_0_19_3_) =l= 0 ;
c16_337__hi.. 0 + 0 + 6876186.7206468787 - ((-0.02830741017010378) + 6876186.7489542887*phi_bar_0_2_0_22_0_) =l= 0 ;
c16_338__hi.. 79340.616007463977*x_0_2_ + 24185.740314373819*y_0_2_ + (-20065287.309146766) - ((-0.082944850265989259) + 8682006.667675936*phi_bar_0_2_0_22_1_) =l= 0 ;
c16_339__hi.. 0 + 19500*y_0_2_ + (-6876186.7206468787) + (-1385719.9190296829) - ((-0.034092322395906614) + 0.034092322395906614*phi_bar_0_2_0_22_2_) =l= 0 ;
c16_340__hi.. (-79340.616007463977)*x_0_2_ + (-4685.740314373819)*y_0_2_ + 18679567.390117086 - ((-0.07722594487802467) + 5037193.9504328845*phi_bar_0_2_0_22_3_) =l= 0 ;
c16_341__hi.. 0 + 0 + 2741050.5689623659 - ((-0.011284167505171316) + 2741050.5802465333*phi_bar_0_2_0_23_0_) =l= 0 ;
c16_342__hi.. 53840.616007463977*x_0_2_ + 24185.740314373819*y_0_2_ + (-14168711.455703219) - ((-0.058571755358981015) + 6269411.7402972737*phi_bar_0_2_0_23_1_) =l= 0 ;
c16_343__hi.. (-25500)*x_0_2_ + 0 + (-2741050.5689623659) + 5896575.853443549 - ((-0.035663760010786597) + 0.035663760010786597*phi_bar_0_2_0_23_2_) =l= 0 ;
c16_344__hi.. (-79340.616007463977)*x_0_2_ + (-24185.740314373819)*y_0_2_ + 20065287.309146766 - ((-0.082944850265989259) + 7053337.0904526515*phi_bar_0_2_0_23_3_) =l= 0 ;
c16_345__hi.. 0 + 19500*y_0_2_ + (-4666186.7206468787) + (-1385719.9190296829) - ((-0.024994347163779112) + 0.024994347163779112*phi_bar_0_2_0_24_0_) =l= 0 ;
c16_346__hi.. (-25500)*x_0_2_ + 0 + (-531050.5689623656) + 5896575.853443549 - ((-0.026565784778659087) + 932191.3545978565*phi_bar_0_2_0_24_1_) =l= 0 ;
c16_347__hi.. 0 + (-19500)*y_0_2_ + 6876186.7206468787 + 1385719.9190296829 - ((-0.034092322395906614) + 8892329.889040065*phi_bar_0_2_0_24_2_) =l= 0 ;
c16_348__hi.. 25500*x_0_2_ + 0 + 2741050.5689623659 + (-5896575.853443549) - ((-0.035663760010786597) + 5153645.50763169*phi_bar_0_2_0_24_3_) =l= 0 ;
c16_349__hi.. 0 + 0 + 2381425.9685626179 - ((-0.009803689809560159) + 2381425.9783663079*phi_bar_0_2_0_26_0_) =l= 0 ;
c16_350__hi.. 77840.616007463977*x_0_2_ + (-23814.25968562618)*y_0_2_ + (-16307427.028391503) - ((-0.067468398324291398) + 9826825.434965333*phi_bar_0_2_0_26_1_) =l= 0 ;
c16_351__hi.. 22500*x_0_2_ + 0 + (-2381425.9685626179) + (-5202861.047156072) - ((-0.031315094961573635) + 0.031315094961573635*phi_bar_0_2_0_26_2_) =l= 0 ;
c16_352__hi.. (-55340.616007463977)*x_0_2_ + 23814.25968562618*y_0_2_ + 11104565.981235432 - ((-0.045962530364548684) + 4332969.401145185*phi_bar_0_2_0_26_3_) =l= 0 ;
c16_353__hi.. 0 + 0 + 6227249.2805971187 - ((-0.025635909375183893) + 6227249.3062330279*phi_bar_0_2_0_27_0_) =l= 0 ;
c16_354__hi.. 77840.616007463977*x_0_2_ + (-5814.2596856261807)*y_0_2_ + (-17586553.107495826) - ((-0.07272044770652881) + 7965770.239324277*phi_bar_0_2_0_27_1_) =l= 0 ;
c16_355__hi.. 0 + 18000*y_0_2_ + (-6227249.2805971187) + (-1279126.0791043225) - ((-0.030975828352848053) + 0.030975828352848053*phi_bar_0_2_0_27_2_) =l= 0 ;
c16_356__hi.. (-77840.616007463977)*x_0_2_ + 23814.25968562618*y_0_2_ + 16307427.028391503 - ((-0.067468398324291398) + 5624065.2141167326*phi_bar_0_2_0_27_3_) =l= 0 ;
c16_357__hi.. 0 + 18000*y_0_2_ + (-4427249.2805971187) + (-1279126.0791043225) - ((-0.023565712779169544) + 0.023565712779169544*phi_bar_0_2_0_29_0_) =l= 0 ;
c16_358__hi.. (-22500)*x_0_2_ + 0 + 2381425.9685626179 + 5202861.047156072 - ((-0.031315094961573635) + 3672521.7913433919*phi_bar_0_2_0_29_1_) =l= 0 ;
c16_359__hi.. 0 + (-18000)*y_0_2_ + 6227249.2805971187 + 1279126.0791043225 - ((-0.030975828352848053) + 8088304.5124660525*phi_bar_0_2_0_29_2_) =l= 0 ;
c16_360__hi.. 22500*x_0_2_ + 0 + (-581425.9685626181) + (-5202861.047156072) - ((-0.023904979387895129) + 1547334.2638766824*phi_bar_0_2_0_29_3_) =l= 0 ;
c16_361__hi.. 0 + 0 + 5260187.699800126 - ((-0.021654777108200587) + 5260187.7214549035*phi_bar_0_2_0_31_0_) =l= 0 ;
c16_362__hi.. 80840.616007463977*x_0_2_ + (-49314.25968562618)*y_0_2_ + (-15189046.555947859) - ((-0.06291904983297988) + 12747154.992819123*phi_bar_0_2_0_31_1_) =l= 0 ;
c16_363__hi.. 24000*x_0_2_ + 0 + (-5260187.699800126) + (-5549718.4502998106) - ((-0.044600275937014967) + 0.044600275937014967*phi_bar_0_2_0_31_2_) =l= 0 ;
c16_364__hi.. (-56840.616007463977)*x_0_2_ + 49314.25968562618*y_0_2_ + 9639328.105648044 - ((-0.03999230879699616) + 5658384.380007442*phi_bar_0_2_0_31_3_) =l= 0 ;
c16_365__hi.. 0 + 0 + 5389374.4004975986 - ((-0.022186603987506413) + 5389374.4226842029*phi_bar_0_2_0_32_0_) =l= 0 ;
c16_366__hi.. 80840.616007463977*x_0_2_ + (-34314.25968562618)*y_0_2_ + (-16254984.95520146) - ((-0.067278937259870858) + 11196275.663101422*phi_bar_0_2_0_32_1_) =l= 0 ;
c16_367__hi.. 0 + 15000*y_0_2_ + (-5389374.4004975986) + (-1065938.3992536021) - ((-0.026636536468893208) + 0.026636536468893208*phi_bar_0_2_0_32_2_) =l= 0 ;
c16_368__hi.. (-80840.616007463977)*x_0_2_ + 49314.25968562618*y_0_2_ + 15189046.555947859 - ((-0.06291904983297988) + 7035553.2471642438*phi_bar_0_2_0_32_3_) =l= 0 ;
c16_369__hi.. 0 + 15000*y_0_2_ + (-3789374.400497599) + (-1065938.3992536021) - ((-0.02004976707006787) + 0.02004976707006787*phi_bar_0_2_0_34_0_) =l= 0 ;
c16_370__hi.. (-24000)*x_0_2_ + 0 + 5260187.699800126 + 5549718.4502998106 - ((-0.044600275937014967) + 6637356.58863046*phi_bar_0_2_0_34_1_) =l= 0 ;
c16_371__hi.. 0 + (-15000)*y_0_2_ + 5389374.4004975986 + 1065938.3992536021 - ((-0.026636536468893208) + 6940253.761211723*phi_bar_0_2_0_34_2_) =l= 0 ;
c16_372__hi.. 24000*x_0_2_ + 0 + (-3660187.6998001258) + (-5549718.4502998106) - ((-0.038013506538189627) + 0.038013506538189627*phi_bar_0_2_0_34_3_) =l= 0 ;
c16_373__hi.. 0 + 0 + 8780187.699800126 - ((-0.036145669785616334) + 8780187.735945796*phi_bar_0_2_0_36_0_) =l= 0 ;
c16_374__hi.. 77840.616007463977*x_0_2_ + (-82314.25968562618)*y_0_2_ + (-12150267.271302454) - ((-0.05048576802208312) + 15875254.820885293*phi_bar_0_2_0_36_1_) =l= 0 ;
c16_375__hi.. 24000*x_0_2_ + 0 + (-8780187.699800126) + (-5549718.4502998106) - ((-0.05909116861443072) + 0.05909116861443072*phi_bar_0_2_0_36_2_) =l= 0 ;
c16_376__hi.. (-53840.616007463977)*x_0_2_ + 82314.25968562618*y_0_2_ + 6600548.8210026445 - ((-0.027577599738133184) + 7090092.527093281*phi_bar_0_2_0_36_3_) =l= 0 ;
c16_377__hi.. 0 + 0 + 6746186.7206468787 - ((-0.027772235156449217) + 6746186.748419113*phi_bar_0_2_0_37_0_) =l= 0 ;
c16_378__hi.. 77840.616007463977*x_0_2_ + (-62814.25968562618)*y_0_2_ + (-13535987.190332137) - ((-0.05613578810741402) + 13859111.692234453*phi_bar_0_2_0_37_1_) =l= 0 ;
c16_379__hi.. 0 + 19500*y_0_2_ + (-6746186.7206468787) + (-1385719.9190296829) - ((-0.033557147382252059) + 0.033557147382252059*phi_bar_0_2_0_37_2_) =l= 0 ;
c16_380__hi.. (-77840.616007463977)*x_0_2_ + 82314.25968562618*y_0_2_ + 12150267.271302454 - ((-0.05048576802208312) + 8467261.394231507*phi_bar_0_2_0_37_3_) =l= 0 ;
c16_381__hi.. 0 + 19500*y_0_2_ + (-4666186.7206468787) + (-1385719.9190296829) - ((-0.024994347163779112) + 0.024994347163779112*phi_bar_0_2_0_39_0_) =l= 0 ;
c16_382__hi.. (-24000)*x_0_2_ + 0 + 8780187.699800126 + 5549718.4502998106 - ((-0.05909116861443072) + 10157356.603121353*phi_bar_0_2_0_39_1_) =l= 0 ;
c16_383__hi.. 0 + (-19500)*y_0_2_ + 6746186.7206468787 + 1385719.9190296829 - ((-0.033557147382252059) + 8762329.88850489*phi_bar_0_2_0_39_2_) =l= 0 ;
c16_384__hi.. 24000*x_0_2_ + 0 + (-6700187.699800126) + (-5549718.4502998106) - ((-0.05052836839595777) + 0.05052836839595777*phi_bar_0_2_0_39_3_) =l= 0 ;
c16_385__hi.. 0 + 0 + 2267504.6840540175 - ((-0.0026114229044667935) + 2267504.6866654404*phi_bar_0_2_1_2_0_) =l= 0 ;
c16_386__hi.. 26163.515585238667*x_0_2_ + 119935.05201075121*y_0_2_ + (-36350976.018232167) - ((-0.04200579558838384) + 0.04200579558838384*phi_bar_0_2_1_2_1_) =l= 0 ;
c16_387__hi.. 0 + 19500*y_0_2_ + (-2267504.6840540175) + (-2253742.973918973) - ((-0.0052294544398622) + 0.0052294544398622*phi_bar_0_2_1_2_2_) =l= 0 ;
c16_388__hi.. (-26163.515585238667)*x_0_2_ + (-100435.05201075121)*y_0_2_ + 34097233.0443132 - ((-0.039388375942547439) + 32795547.34075639*phi_bar_0_2_1_2_3_) =l= 0 ;
c16_389__hi.. 0 + 0 + 12793072.214480128 - ((-0.014733430115637753) + 12793072.229213558*phi_bar_0_2_1_3_0_) =l= 0 ;
c16_390__hi.. 2163.515585238667*x_0_2_ + 119935.05201075121*y_0_2_ + (-15721367.696511978) - ((-0.018244016023379155) + 0.018244016023379155*phi_bar_0_2_1_3_1_) =l= 0 ;
c16_391__hi.. (-24000)*x_0_2_ + 0 + (-12793072.214480128) + 20629608.321720194 - ((-0.038519623904131467) + 3663986.539689937*phi_bar_0_2_1_3_2_) =l= 0 ;
c16_392__hi.. (-26163.515585238667)*x_0_2_ + (-119935.05201075121)*y_0_2_ + 36350976.018232167 - ((-0.04200579558838384) + 35679713.532563955*phi_bar_0_2_1_3_3_) =l= 0 ;
c16_393__hi.. 0 + 19500*y_0_2_ + (-187504.68405401788) + (-2253742.973918973) - ((-0.0028339755332521302) + 0.0028339755332521302*phi_bar_0_2_1_4_0_) =l= 0 ;
c16_394__hi.. (-24000)*x_0_2_ + 0 + (-10713072.214480128) + 20629608.321720194 - ((-0.0361241449975214) + 5743986.5372944577*phi_bar_0_2_1_4_1_) =l= 0 ;
c16_395__hi.. 0 + (-19500)*y_0_2_ + 2267504.6840540175 + 2253742.973918973 - ((-0.0052294544398622) + 5151670.878473626*phi_bar_0_2_1_4_2_) =l= 0 ;
c16_396__hi.. 24000*x_0_2_ + 0 + 12793072.214480128 + (-20629608.321720194) - ((-0.038519623904131467) + 0.038519623904131467*phi_bar_0_2_1_4_3_) =l= 0 ;
c16_397__hi.. 0 + 0 + 2581928.121288942 - ((-0.0029735357466014558) + 2581928.1242624777*phi_bar_0_2_1_7_0_) =l= 0 ;
c16_398__hi.. 27663.515585238667*x_0_2_ + 89935.05201075121*y_0_2_ + (-34173029.655387416) - ((-0.039464505129756064) + 0.039464505129756064*phi_bar_0_2_1_7_1_) =l= 0 ;
c16_399__hi.. 0 + 21000*y_0_2_ + (-2581928.121288942) + (-2427107.8180665867) - ((-0.0057929543231811246) + 0.0057929543231811246*phi_bar_0_2_1_7_2_) =l= 0 ;
c16_400__hi.. (-27663.515585238667)*x_0_2_ + (-68935.05201075121)*y_0_2_ + 31745921.837320834 - ((-0.036646451427402589) + 29165075.81751237*phi_bar_0_2_1_7_3_) =l= 0 ;
c16_401__hi.. 0 + 0 + 8993505.201075121 - ((-0.010357573079645872) + 8993505.211432695*phi_bar_0_2_1_8_0_) =l= 0 ;
c16_402__hi.. 5163.515585238667*x_0_2_ + 89935.05201075121*y_0_2_ + (-14832771.853774738) - ((-0.01718624250417178) + 0.01718624250417178*phi_bar_0_2_1_8_1_) =l= 0 ;
c16_403__hi.. (-22500)*x_0_2_ + 0 + (-8993505.201075121) + 19340257.801612683 - ((-0.03265712975635873) + 6434987.3775042975*phi_bar_0_2_1_8_2_) =l= 0 ;
c16_404__hi.. (-27663.515585238667)*x_0_2_ + (-89935.05201075121)*y_0_2_ + 34173029.655387416 - ((-0.039464505129756064) + 32271100.947150584*phi_bar_0_2_1_8_3_) =l= 0 ;
c16_405__hi.. 0 + 21000*y_0_2_ + (-481928.12128894217) + (-2427107.8180665867) - ((-0.0033744419655459576) + 0.0033744419655459576*phi_bar_0_2_1_9_0_) =l= 0 ;
c16_406__hi.. (-22500)*x_0_2_ + 0 + (-6893505.2010751218) + 19340257.801612683 - ((-0.030238617398723567) + 8534987.375085786*phi_bar_0_2_1_9_1_) =l= 0 ;
c16_407__hi.. 0 + (-21000)*y_0_2_ + 2581928.121288942 + 2427107.8180665867 - ((-0.0057929543231811246) + 5687953.2539020628*phi_bar_0_2_1_9_2_) =l= 0 ;
c16_408__hi.. 22500*x_0_2_ + 0 + 8993505.201075121 + (-19340257.801612683) - ((-0.03265712975635873) + 0.03265712975635873*phi_bar_0_2_1_9_3_) =l= 0 ;
c16_409__hi.. 0 + 0 + 1744234.3723492445 - ((-0.0020087868495898414) + 1744234.3743580314*phi_bar_0_2_1_12_0_) =l= 0 ;
c16_410__hi.. 26163.515585238667*x_0_2_ + 58435.05201075121*y_0_2_ + (-29243017.408180024) - ((-0.03375211615809466) + 0.03375211615809466*phi_bar_0_2_1_12_1_) =l= 0 ;
c16_411__hi.. 0 + 15000*y_0_2_ + (-1744234.3723492445) + (-1733648.4414761332) - ((-0.004022657261432462) + 0.004022657261432462*phi_bar_0_2_1_12_2_) =l= 0 ;
c16_412__hi.. (-26163.515585238667)*x_0_2_ + (-43435.05201075121)*y_0_2_ + 27509368.96670389 - ((-0.031740182245503117) + 24364907.70316774*phi_bar_0_2_1_12_3_) =l= 0 ;
c16_413__hi.. 0 + 0 + 6622639.227885139 - ((-0.0076271118156188708) + 6622639.235512251*phi_bar_0_2_1_13_0_) =l= 0 ;
c16_414__hi.. 663.51558523866697*x_0_2_ + 58435.05201075121*y_0_2_ + (-7324058.566352318) - ((-0.008502219598325479) + 0.008502219598325479*phi_bar_0_2_1_13_1_) =l= 0 ;
c16_415__hi.. (-25500)*x_0_2_ + 0 + (-6622639.227885139) + 21918958.841827706 - ((-0.03289994271589344) + 10862985.690393398*phi_bar_0_2_1_13_2_) =l= 0 ;
c16_416__hi.. (-26163.515585238667)*x_0_2_ + (-58435.05201075121)*y_0_2_ + 29243017.408180024 - ((-0.03375211615809466) + 26583497.081479795*phi_bar_0_2_1_13_3_) =l= 0 ;
c16_417__hi.. 0 + 15000*y_0_2_ + (-44234.372349244586) + (-1733648.4414761332) - ((-0.0020648139242992317) + 17080.253415450054*phi_bar_0_2_1_14_0_) =l= 0 ;
c16_418__hi.. (-25500)*x_0_2_ + 0 + (-4922639.227885139) + 21918958.841827706 - ((-0.030942099378760215) + 12562985.688435555*phi_bar_0_2_1_14_1_) =l= 0 ;
c16_419__hi.. 0 + (-15000)*y_0_2_ + 1744234.3723492445 + 1733648.4414761332 - ((-0.004022657261432462) + 3962823.7526720208*phi_bar_0_2_1_14_2_) =l= 0 ;
c16_420__hi.. 25500*x_0_2_ + 0 + 6622639.227885139 + (-21918958.841827706) - ((-0.03289994271589344) + 0.03289994271589344*phi_bar_0_2_1_14_3_) =l= 0 ;
c16_421__hi.. 0 + 0 + 2721928.121288942 - ((-0.0031347699037771334) + 2721928.124423712*phi_bar_0_2_1_17_0_) =l= 0 ;
c16_422__hi.. 29163.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-28701151.253738008) - ((-0.0331037115217887) + 0.0331037115217887*phi_bar_0_2_1_17_1_) =l= 0 ;
c16_423__hi.. 0 + 21000*y_0_2_ + (-2721928.121288942) + (-2427107.8180665867) - ((-0.005954188480356803) + 0.005954188480356803*phi_bar_0_2_1_17_2_) =l= 0 ;
c16_424__hi.. (-29163.515585238667)*x_0_2_ + (-10435.052010751213)*y_0_2_ + 26274043.435671419 - ((-0.030294766769160129) + 21541143.413318366*phi_bar_0_2_1_17_3_) =l= 0 ;
c16_425__hi.. 0 + 0 + 3562639.2278851387 - ((-0.004102993808779056) + 3562639.2319881325*phi_bar_0_2_1_18_0_) =l= 0 ;
c16_426__hi.. 3663.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-6782192.4119103048) - ((-0.007847312751547371) + 0.007847312751547371*phi_bar_0_2_1_18_1_) =l= 0 ;
c16_427__hi.. (-25500)*x_0_2_ + 0 + (-3562639.2278851387) + 21918958.841827706 - ((-0.029375824709053634) + 13922985.68686928*phi_bar_0_2_1_18_2_) =l= 0 ;
c16_428__hi.. (-29163.515585238667)*x_0_2_ + (-31435.052010751213)*y_0_2_ + 28701151.253738008 - ((-0.0331037115217887) + 24647168.542947479*phi_bar_0_2_1_18_3_) =l= 0 ;
c16_429__hi.. 0 + 21000*y_0_2_ + (-341928.12128894217) + (-2427107.8180665867) - ((-0.00321320780837028) + 0.00321320780837028*phi_bar_0_2_1_19_0_) =l= 0 ;
c16_430__hi.. (-25500)*x_0_2_ + 0 + (-1182639.2278851387) + 21918958.841827706 - ((-0.02663484403706711) + 16302985.684128299*phi_bar_0_2_1_19_1_) =l= 0 ;
c16_431__hi.. 0 + (-21000)*y_0_2_ + 2721928.121288942 + 2427107.8180665867 - ((-0.005954188480356803) + 5827953.254063297*phi_bar_0_2_1_19_2_) =l= 0 ;
c16_432__hi.. 25500*x_0_2_ + 0 + 3562639.2278851387 + (-21918958.841827706) - ((-0.029375824709053634) + 0.029375824709053634*phi_bar_0_2_1_19_3_) =l= 0 ;
c16_433__hi.. 0 + 0 + 6297504.684054018 - ((-0.0072526632860238048) + 6297504.691306681*phi_bar_0_2_1_22_0_) =l= 0 ;
c16_434__hi.. 72663.51558523866*x_0_2_ + 118435.05201075121*y_0_2_ + (-76147477.29741743) - ((-0.08785698329720595) + 0.08785698329720595*phi_bar_0_2_1_22_1_) =l= 0 ;
c16_435__hi.. 0 + 19500*y_0_2_ + (-6297504.684054018) + (-2253742.973918973) - ((-0.009870694821419211) + 0.009870694821419211*phi_bar_0_2_1_22_2_) =l= 0 ;
c16_436__hi.. (-72663.51558523866)*x_0_2_ + (-98935.05201075121)*y_0_2_ + 73893734.323498458 - ((-0.0852427560027037) + 64459239.71055348*phi_bar_0_2_1_22_3_) =l= 0 ;
c16_437__hi.. 0 + 0 + 13422639.227885138 - ((-0.01545848516415179) + 13422639.243343623*phi_bar_0_2_1_23_0_) =l= 0 ;
c16_438__hi.. 47163.515585238667*x_0_2_ + 118435.05201075121*y_0_2_ + (-54228518.455589734) - ((-0.06260031190676425) + 0.06260031190676425*phi_bar_0_2_1_23_1_) =l= 0 ;
c16_439__hi.. (-25500)*x_0_2_ + 0 + (-13422639.227885138) + 21918958.841827706 - ((-0.04073131606442637) + 4062985.6982247713*phi_bar_0_2_1_23_2_) =l= 0 ;
c16_440__hi.. (-72663.51558523866)*x_0_2_ + (-118435.05201075121)*y_0_2_ + 76147477.29741743 - ((-0.08785698329720595) + 67343405.90235786*phi_bar_0_2_1_23_3_) =l= 0 ;
c16_441__hi.. 0 + 19500*y_0_2_ + (-4087504.6840540175) + (-2253742.973918973) - ((-0.0073254984831460116) + 0.0073254984831460116*phi_bar_0_2_1_24_0_) =l= 0 ;
c16_442__hi.. (-25500)*x_0_2_ + 0 + (-11212639.227885138) + 21918958.841827706 - ((-0.03818611972615317) + 6272985.695679575*phi_bar_0_2_1_24_1_) =l= 0 ;
c16_443__hi.. 0 + (-19500)*y_0_2_ + 6297504.684054018 + 2253742.973918973 - ((-0.009870694821419211) + 9181670.883114868*phi_bar_0_2_1_24_2_) =l= 0 ;
c16_444__hi.. 25500*x_0_2_ + 0 + 13422639.227885138 + (-21918958.841827706) - ((-0.04073131606442637) + 0.04073131606442637*phi_bar_0_2_1_24_3_) =l= 0 ;
c16_445__hi.. 0 + 0 + 5693081.2468190929 - ((-0.006556565404025238) + 5693081.2533756578*phi_bar_0_2_1_27_0_) =l= 0 ;
c16_446__hi.. 71163.51558523866*x_0_2_ + 88435.05201075121*y_0_2_ + (-71390829.89435765) - ((-0.08234958800863033) + 0.08234958800863033*phi_bar_0_2_1_27_1_) =l= 0 ;
c16_447__hi.. 0 + 18000*y_0_2_ + (-5693081.2468190929) + (-2080378.12977136) - ((-0.0089732098982363839) + 0.0089732098982363839*phi_bar_0_2_1_27_2_) =l= 0 ;
c16_448__hi.. (-71163.51558523866)*x_0_2_ + (-70435.05201075121)*y_0_2_ + 69310451.76458628 - ((-0.07993825790645341) + 59215353.720550597*phi_bar_0_2_1_27_3_) =l= 0 ;
c16_449__hi.. 0 + 0 + 8843505.201075121 - ((-0.010184822196957644) + 8843505.211259944*phi_bar_0_2_1_28_0_) =l= 0 ;
c16_450__hi.. 48663.515585238667*x_0_2_ + 88435.05201075121*y_0_2_ + (-52050572.092744976) - ((-0.060061465055376448) + 0.060061465055376448*phi_bar_0_2_1_28_1_) =l= 0 ;
c16_451__hi.. (-22500)*x_0_2_ + 0 + (-8843505.201075121) + 19340257.801612683 - ((-0.032484378873670505) + 6584987.3773315465*phi_bar_0_2_1_28_2_) =l= 0 ;
c16_452__hi.. (-71163.51558523866)*x_0_2_ + (-88435.05201075121)*y_0_2_ + 71390829.89435765 - ((-0.08234958800863033) + 61877660.974522077*phi_bar_0_2_1_28_3_) =l= 0 ;
c16_453__hi.. 0 + 18000*y_0_2_ + (-3893081.2468190934) + (-2080378.12977136) - ((-0.0069001993059776686) + 0.0069001993059776686*phi_bar_0_2_1_29_0_) =l= 0 ;
c16_454__hi.. (-22500)*x_0_2_ + 0 + (-7043505.2010751218) + 19340257.801612683 - ((-0.030411368281411794) + 8384987.375258536*phi_bar_0_2_1_29_1_) =l= 0 ;
c16_455__hi.. 0 + (-18000)*y_0_2_ + 5693081.2468190929 + 2080378.12977136 - ((-0.0089732098982363839) + 8355388.507352446*phi_bar_0_2_1_29_2_) =l= 0 ;
c16_456__hi.. 22500*x_0_2_ + 0 + 8843505.201075121 + (-19340257.801612683) - ((-0.032484378873670505) + 0.032484378873670505*phi_bar_0_2_1_29_3_) =l= 0 ;
c16_457__hi.. 0 + 0 + 4944234.3723492445 - ((-0.0056941390136053347) + 4944234.378043383*phi_bar_0_2_1_32_0_) =l= 0 ;
c16_458__hi.. 74163.51558523866*x_0_2_ + 59935.05201075121*y_0_2_ + (-70675598.89576803) - ((-0.08150496419136162) + 0.08150496419136162*phi_bar_0_2_1_32_1_) =l= 0 ;
c16_459__hi.. 0 + 15000*y_0_2_ + (-4944234.3723492445) + (-1733648.4414761332) - ((-0.0077080094254479547) + 0.0077080094254479547*phi_bar_0_2_1_32_2_) =l= 0 ;
c16_460__hi.. (-74163.51558523866)*x_0_2_ + (-44935.05201075121)*y_0_2_ + 68941950.45429189 - ((-0.07949841855432839) + 57500884.11985687*phi_bar_0_2_1_32_3_) =l= 0 ;
c16_461__hi.. 0 + 0 + 6393072.214480128 - ((-0.0073627257876067677) + 6393072.221842854*phi_bar_0_2_1_33_0_) =l= 0 ;
c16_462__hi.. 50163.515585238667*x_0_2_ + 59935.05201075121*y_0_2_ + (-50045990.57404783) - ((-0.057726605447333629) + 0.057726605447333629*phi_bar_0_2_1_33_1_) =l= 0 ;
c16_463__hi.. (-24000)*x_0_2_ + 0 + (-6393072.214480128) + 20629608.321720194 - ((-0.031148919576100487) + 10063986.532319233*phi_bar_0_2_1_33_2_) =l= 0 ;
c16_464__hi.. (-74163.51558523866)*x_0_2_ + (-59935.05201075121)*y_0_2_ + 70675598.89576803 - ((-0.08150496419136162) + 59719473.49816354*phi_bar_0_2_1_33_3_) =l= 0 ;
c16_465__hi.. 0 + 15000*y_0_2_ + (-3344234.372349245) + (-1733648.4414761332) - ((-0.0058653333434402089) + 0.0058653333434402089*phi_bar_0_2_1_34_0_) =l= 0 ;
c16_466__hi.. (-24000)*x_0_2_ + 0 + (-4793072.214480128) + 20629608.321720194 - ((-0.02930624349409274) + 11663986.530476557*phi_bar_0_2_1_34_1_) =l= 0 ;
c16_467__hi.. 0 + (-15000)*y_0_2_ + 4944234.3723492445 + 1733648.4414761332 - ((-0.0077080094254479547) + 7162823.7563573737*phi_bar_0_2_1_34_2_) =l= 0 ;
c16_468__hi.. 24000*x_0_2_ + 0 + 6393072.214480128 + (-20629608.321720194) - ((-0.031148919576100487) + 0.031148919576100487*phi_bar_0_2_1_34_3_) =l= 0 ;
c16_469__hi.. 0 + 0 + 6167504.684054018 - ((-0.007102945854360676) + 6167504.6911569638*phi_bar_0_2_1_37_0_) =l= 0 ;
c16_470__hi.. 71163.51558523866*x_0_2_ + 31435.052010751213*y_0_2_ + (-64802965.81674834) - ((-0.07472139390133629) + 0.07472139390133629*phi_bar_0_2_1_37_1_) =l= 0 ;
c16_471__hi.. 0 + 19500*y_0_2_ + (-6167504.684054018) + (-2253742.973918973) - ((-0.009720977389756083) + 0.009720977389756083*phi_bar_0_2_1_37_2_) =l= 0 ;
c16_472__hi.. (-71163.51558523866)*x_0_2_ + (-11935.052010751213)*y_0_2_ + 62549222.842829369 - ((-0.07211932475567578) + 50562855.145161204*phi_bar_0_2_1_37_3_) =l= 0 ;
c16_473__hi.. 0 + 0 + 3353072.2144801286 - ((-0.0038616412317920503) + 3353072.2183417697*phi_bar_0_2_1_38_0_) =l= 0 ;
c16_474__hi.. 47163.515585238667*x_0_2_ + 31435.052010751213*y_0_2_ + (-44173357.49502816) - ((-0.05093851948696959) + 0.05093851948696959*phi_bar_0_2_1_38_1_) =l= 0 ;
c16_475__hi.. (-24000)*x_0_2_ + 0 + (-3353072.2144801286) + 20629608.321720194 - ((-0.027647835020285769) + 13103986.528818147*phi_bar_0_2_1_38_2_) =l= 0 ;
c16_476__hi.. (-71163.51558523866)*x_0_2_ + (-31435.052010751213)*y_0_2_ + 64802965.81674834 - ((-0.07472139390133629) + 53447021.33695343*phi_bar_0_2_1_38_3_) =l= 0 ;
c16_477__hi.. 0 + 19500*y_0_2_ + (-4087504.6840540175) + (-2253742.973918973) - ((-0.0073254984831460116) + 0.0073254984831460116*phi_bar_0_2_1_39_0_) =l= 0 ;
c16_478__hi.. (-24000)*x_0_2_ + 0 + (-1273072.2144801286) + 20629608.321720194 - ((-0.0252523561136757) + 15183986.526422668*phi_bar_0_2_1_39_1_) =l= 0 ;
c16_479__hi.. 0 + (-19500)*y_0_2_ + 6167504.684054018 + 2253742.973918973 - ((-0.009720977389756083) + 9051670.882965151*phi_bar_0_2_1_39_2_) =l= 0 ;
c16_480__hi.. 24000*x_0_2_ + 0 + 3353072.2144801286 + (-20629608.321720194) - ((-0.027647835020285769) + 0.027647835020285769*phi_bar_0_2_1_39_3_) =l= 0 ;
c16_481__hi.. 0 + 0 + 2693973.7527431329 - ((-0.0033573818489110747) + 2693973.7561005149*phi_bar_0_2_2_2_0_) =l= 0 ;
c16_482__hi.. 31084.312531651536*x_0_2_ + 110567.58843360975*y_0_2_ + (-33929659.39764592) - ((-0.04242819032570373) + 0.04242819032570373*phi_bar_0_2_2_2_1_) =l= 0 ;
c16_483__hi.. 0 + 19500*y_0_2_ + (-2693973.7527431329) + (-1614039.3708853005) - ((-0.005393190634244424) + 0.005393190634244424*phi_bar_0_2_2_2_2_) =l= 0 ;
c16_484__hi.. (-31084.312531651536)*x_0_2_ + (-91067.58843360975)*y_0_2_ + 32315620.026760619 - ((-0.040393468987067534) + 29855578.664594315*phi_bar_0_2_2_2_3_) =l= 0 ;
c16_485__hi.. 0 + 0 + 11793876.09958504 - ((-0.014698192773680091) + 11793876.114283232*phi_bar_0_2_2_3_0_) =l= 0 ;
c16_486__hi.. 7084.312531651536*x_0_2_ + 110567.58843360975*y_0_2_ + (-14798845.24826836) - ((-0.018581232714415443) + 740559.3260852478*phi_bar_0_2_2_3_1_) =l= 0 ;
c16_487__hi.. (-24000)*x_0_2_ + 0 + (-11793876.09958504) + 19130814.149377562 - ((-0.038570001204961839) + 3164388.4822927713*phi_bar_0_2_2_3_2_) =l= 0 ;
c16_488__hi.. (-31084.312531651536)*x_0_2_ + (-110567.58843360975)*y_0_2_ + 33929659.39764592 - ((-0.04242819032570373) + 32100041.252785522*phi_bar_0_2_2_3_3_) =l= 0 ;
c16_489__hi.. 0 + 19500*y_0_2_ + (-613973.7527431331) + (-1614039.3708853005) - ((-0.002800977462670556) + 105438.8639013615*phi_bar_0_2_2_4_0_) =l= 0 ;
c16_490__hi.. (-24000)*x_0_2_ + 0 + (-9713876.099585039) + 19130814.149377562 - ((-0.03597778803338797) + 5244388.4797005579*phi_bar_0_2_2_4_1_) =l= 0 ;
c16_491__hi.. 0 + (-19500)*y_0_2_ + 2693973.7527431329 + 1614039.3708853005 - ((-0.005393190634244424) + 4938436.3442928055*phi_bar_0_2_2_4_2_) =l= 0 ;
c16_492__hi.. 24000*x_0_2_ + 0 + 11793876.09958504 + (-19130814.149377562) - ((-0.038570001204961839) + 483457.994847231*phi_bar_0_2_2_4_3_) =l= 0 ;
c16_493__hi.. 0 + 0 + 3041202.5029541436 - ((-0.003790117877683245) + 3041202.5067442614*phi_bar_0_2_2_7_0_) =l= 0 ;
c16_494__hi.. 32584.312531651536*x_0_2_ + 80567.58843360975*y_0_2_ + (-32642197.788312323) - ((-0.040788854436646108) + 0.040788854436646108*phi_bar_0_2_2_7_1_) =l= 0 ;
c16_495__hi.. 0 + 21000*y_0_2_ + (-3041202.5029541436) + (-1738196.2455687851) - ((-0.005982527338811468) + 0.005982527338811468*phi_bar_0_2_2_7_2_) =l= 0 ;
c16_496__hi.. (-32584.312531651536)*x_0_2_ + (-59567.58843360975)*y_0_2_ + 30904001.54274354 - ((-0.038598924985459346) + 27164799.86527296*phi_bar_0_2_2_7_3_) =l= 0 ;
c16_497__hi.. 0 + 0 + 8056758.843360975 - ((-0.010040786727862773) + 8056758.853401762*phi_bar_0_2_2_8_0_) =l= 0 ;
c16_498__hi.. 10084.312531651536*x_0_2_ + 80567.58843360975*y_0_2_ + (-14707059.523270862) - ((-0.018429957393531406) + 0.018429957393531406*phi_bar_0_2_2_8_1_) =l= 0 ;
c16_499__hi.. (-22500)*x_0_2_ + 0 + (-8056758.843360975) + 17935138.265041463 - ((-0.032420607132189409) + 5966614.1984107019*phi_bar_0_2_2_8_2_) =l= 0 ;
c16_500__hi.. (-32584.312531651536)*x_0_2_ + (-80567.58843360975)*y_0_2_ + 32642197.788312323 - ((-0.040788854436646108) + 29581913.421785258*phi_bar_0_2_2_8_3_) =l= 0 ;
c16_501__hi.. 0 + 21000*y_0_2_ + (-941202.5029541433) + (-1738196.2455687851) - ((-0.0033653890405878498) + 0.0033653890405878498*phi_bar_0_2_2_9_0_) =l= 0 ;
c16_502__hi.. (-22500)*x_0_2_ + 0 + (-5956758.843360975) + 17935138.265041463 - ((-0.029803468833965792) + 8066614.1957935635*phi_bar_0_2_2_9_1_) =l= 0 ;
c16_503__hi.. 0 + (-21000)*y_0_2_ + 3041202.5029541436 + 1738196.2455687851 - ((-0.005982527338811468) + 5458316.063259036*phi_bar_0_2_2_9_2_) =l= 0 ;
c16_504__hi.. 22500*x_0_2_ + 0 + 8056758.843360975 + (-17935138.265041463) - ((-0.032420607132189409) + 0.032420607132189409*phi_bar_0_2_2_9_3_) =l= 0 ;
c16_505__hi.. 0 + 0 + 2072287.5021101022 - ((-0.002582601422239288) + 2072287.5046927037*phi_bar_0_2_2_12_0_) =l= 0 ;
c16_506__hi.. 31084.312531651536*x_0_2_ + 49067.58843360975*y_0_2_ + (-28839227.535623048) - ((-0.036013458691062504) + 0.036013458691062504*phi_bar_0_2_2_12_1_) =l= 0 ;
c16_507__hi.. 0 + 15000*y_0_2_ + (-2072287.5021101022) + (-1241568.7468348464) - ((-0.004148608180188018) + 0.004148608180188018*phi_bar_0_2_2_12_2_) =l= 0 ;
c16_508__hi.. (-31084.312531651536)*x_0_2_ + (-34067.58843360975)*y_0_2_ + 27597658.788788203 - ((-0.034451231405923946) + 23294841.868348517*phi_bar_0_2_2_12_3_) =l= 0 ;
c16_509__hi.. 0 + 0 + 5560993.3558091056 - ((-0.0069304231845976616) + 5560993.3627395285*phi_bar_0_2_2_13_0_) =l= 0 ;
c16_510__hi.. 5584.312531651536*x_0_2_ + 49067.58843360975*y_0_2_ + (-8512737.501909393) - ((-0.010670598561777203) + 0.010670598561777203*phi_bar_0_2_2_13_1_) =l= 0 ;
c16_511__hi.. (-25500)*x_0_2_ + 0 + (-5560993.3558091056) + 20326490.033713657 - ((-0.032294219642834514) + 10332162.753749659*phi_bar_0_2_2_13_2_) =l= 0 ;
c16_512__hi.. (-31084.312531651536)*x_0_2_ + (-49067.58843360975)*y_0_2_ + 28839227.535623048 - ((-0.036013458691062504) + 25021351.551569574*phi_bar_0_2_2_13_3_) =l= 0 ;
c16_513__hi.. 0 + 15000*y_0_2_ + (-372287.50211010227) + (-1241568.7468348464) - ((-0.0020299724149593756) + 181106.8182610376*phi_bar_0_2_2_14_0_) =l= 0 ;
c16_514__hi.. (-25500)*x_0_2_ + 0 + (-3860993.3558091056) + 20326490.033713657 - ((-0.030175583877605869) + 12032162.751631023*phi_bar_0_2_2_14_1_) =l= 0 ;
c16_515__hi.. 0 + (-15000)*y_0_2_ + 2072287.5021101022 + 1241568.7468348464 - ((-0.004148608180188018) + 3798797.187917542*phi_bar_0_2_2_14_2_) =l= 0 ;
c16_516__hi.. 25500*x_0_2_ + 0 + 5560993.3558091056 + (-20326490.033713657) - ((-0.032294219642834514) + 0.032294219642834514*phi_bar_0_2_2_14_3_) =l= 0 ;
c16_517__hi.. 0 + 0 + 3181202.5029541436 - ((-0.003964593764231486) + 3181202.506918737*phi_bar_0_2_2_17_0_) =l= 0 ;
c16_518__hi.. 34084.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-28995755.559992522) - ((-0.036186747495862037) + 0.036186747495862037*phi_bar_0_2_2_17_1_) =l= 0 ;
c16_519__hi.. 0 + 21000*y_0_2_ + (-3181202.5029541436) + (-1738196.2455687851) - ((-0.0061570032253597095) + 0.0061570032253597095*phi_bar_0_2_2_17_2_) =l= 0 ;
c16_520__hi.. (-34084.312531651536)*x_0_2_ + (-1067.5884336097515)*y_0_2_ + 27257559.31442374 - ((-0.034012404525753437) + 21366303.636173736*phi_bar_0_2_2_17_3_) =l= 0 ;
c16_521__hi.. 0 + 0 + 2500993.3558091056 - ((-0.003116878807186104) + 2500993.3589259842*phi_bar_0_2_2_18_0_) =l= 0 ;
c16_522__hi.. 8584.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-8669265.526278864) - ((-0.010833636475409523) + 0.010833636475409523*phi_bar_0_2_2_18_1_) =l= 0 ;
c16_523__hi.. (-25500)*x_0_2_ + 0 + (-2500993.3558091056) + 20326490.033713657 - ((-0.028480675265422955) + 13392162.749936117*phi_bar_0_2_2_18_2_) =l= 0 ;
c16_524__hi.. (-34084.312531651536)*x_0_2_ + (-22067.58843360975)*y_0_2_ + 28995755.559992522 - ((-0.036186747495862037) + 23783417.192670442*phi_bar_0_2_2_18_3_) =l= 0 ;
c16_525__hi.. 0 + 21000*y_0_2_ + (-801202.5029541433) + (-1738196.2455687851) - ((-0.0031909131540396084) + 0.0031909131540396084*phi_bar_0_2_2_19_0_) =l= 0 ;
c16_526__hi.. (-25500)*x_0_2_ + 0 + (-120993.35580910556) + 20326490.033713657 - ((-0.025514585194102855) + 15772162.746970028*phi_bar_0_2_2_19_1_) =l= 0 ;
c16_527__hi.. 0 + (-21000)*y_0_2_ + 3181202.5029541436 + 1738196.2455687851 - ((-0.0061570032253597095) + 5598316.063433512*phi_bar_0_2_2_19_2_) =l= 0 ;
c16_528__hi.. 25500*x_0_2_ + 0 + 2500993.3558091056 + (-20326490.033713657) - ((-0.028480675265422955) + 0.028480675265422955*phi_bar_0_2_2_19_3_) =l= 0 ;
c16_529__hi.. 0 + 0 + 6723973.752743134 - ((-0.008379794868835447) + 6723973.7611229289*phi_bar_0_2_2_22_0_) =l= 0 ;
c16_530__hi.. 77584.31253165153*x_0_2_ + 109067.58843360975*y_0_2_ + (-70871454.93738146) - ((-0.08849080738909019) + 0.08849080738909019*phi_bar_0_2_2_22_1_) =l= 0 ;
c16_531__hi.. 0 + 19500*y_0_2_ + (-6723973.752743134) + (-1614039.3708853005) - ((-0.010415603654168798) + 0.010415603654168798*phi_bar_0_2_2_22_2_) =l= 0 ;
c16_532__hi.. (-77584.31253165153)*x_0_2_ + (-89567.58843360975)*y_0_2_ + 69257415.56649616 - ((-0.086460171091346849) + 58664565.29515402*phi_bar_0_2_2_22_3_) =l= 0 ;
c16_533__hi.. 0 + 0 + 12360993.355809106 - ((-0.015404966245512235) + 12360993.371214071*phi_bar_0_2_2_23_0_) =l= 0 ;
c16_534__hi.. 52084.312531651536*x_0_2_ + 109067.58843360975*y_0_2_ + (-50544964.903667808) - ((-0.063142612215204258) + 0.063142612215204258*phi_bar_0_2_2_23_1_) =l= 0 ;
c16_535__hi.. (-25500)*x_0_2_ + 0 + (-12360993.355809106) + 20326490.033713657 - ((-0.040768762703749087) + 3532162.7622242025*phi_bar_0_2_2_23_2_) =l= 0 ;
c16_536__hi.. (-77584.31253165153)*x_0_2_ + (-109067.58843360975)*y_0_2_ + 70871454.93738146 - ((-0.08849080738909019) + 60909027.88334113*phi_bar_0_2_2_23_3_) =l= 0 ;
c16_537__hi.. 0 + 19500*y_0_2_ + (-4513973.752743133) + (-1614039.3708853005) - ((-0.0076613771593715607) + 0.0076613771593715607*phi_bar_0_2_2_24_0_) =l= 0 ;
c16_538__hi.. (-25500)*x_0_2_ + 0 + (-10150993.355809106) + 20326490.033713657 - ((-0.03801453620895185) + 5742162.7594699757*phi_bar_0_2_2_24_1_) =l= 0 ;
c16_539__hi.. 0 + (-19500)*y_0_2_ + 6723973.752743134 + 1614039.3708853005 - ((-0.010415603654168798) + 8968436.34931522*phi_bar_0_2_2_24_2_) =l= 0 ;
c16_540__hi.. 25500*x_0_2_ + 0 + 12360993.355809106 + (-20326490.033713657) - ((-0.040768762703749087) + 343674.1193133235*phi_bar_0_2_2_24_3_) =l= 0 ;
c16_541__hi.. 0 + 0 + 6086745.0025321236 - ((-0.0075856445036419206) + 6086745.010117768*phi_bar_0_2_2_27_0_) =l= 0 ;
c16_542__hi.. 76084.31253165153*x_0_2_ + 79067.58843360975*y_0_2_ + (-67192641.55937567) - ((-0.08387600580038451) + 0.08387600580038451*phi_bar_0_2_2_27_1_) =l= 0 ;
c16_543__hi.. 0 + 18000*y_0_2_ + (-6086745.0025321236) + (-1489882.4962018158) - ((-0.009464852613180398) + 0.009464852613180398*phi_bar_0_2_2_27_2_) =l= 0 ;
c16_544__hi.. (-76084.31253165153)*x_0_2_ + (-61067.58843360975)*y_0_2_ + 65702759.06317385 - ((-0.08200406507460653) + 54449305.361589387*phi_bar_0_2_2_27_3_) =l= 0 ;
c16_545__hi.. 0 + 0 + 7906758.843360975 - ((-0.009853848277989659) + 7906758.8532148236*phi_bar_0_2_2_28_0_) =l= 0 ;
c16_546__hi.. 53584.312531651536*x_0_2_ + 79067.58843360975*y_0_2_ + (-49257503.2943342) - ((-0.06150651057764543) + 0.06150651057764543*phi_bar_0_2_2_28_1_) =l= 0 ;
c16_547__hi.. (-22500)*x_0_2_ + 0 + (-7906758.843360975) + 17935138.265041463 - ((-0.032233668682316294) + 6116614.198223763*phi_bar_0_2_2_28_2_) =l= 0 ;
c16_548__hi.. (-76084.31253165153)*x_0_2_ + (-79067.58843360975)*y_0_2_ + 67192641.55937567 - ((-0.08387600580038451) + 56521116.981451936*phi_bar_0_2_2_28_3_) =l= 0 ;
c16_549__hi.. 0 + 18000*y_0_2_ + (-4286745.0025321236) + (-1489882.4962018158) - ((-0.0072215912147030109) + 0.0072215912147030109*phi_bar_0_2_2_29_0_) =l= 0 ;
c16_550__hi.. (-22500)*x_0_2_ + 0 + (-6106758.843360975) + 17935138.265041463 - ((-0.02999040728383891) + 7916614.195980502*phi_bar_0_2_2_29_1_) =l= 0 ;
c16_551__hi.. 0 + (-18000)*y_0_2_ + 6086745.0025321236 + 1489882.4962018158 - ((-0.009464852613180398) + 8158556.629987575*phi_bar_0_2_2_29_2_) =l= 0 ;
c16_552__hi.. 22500*x_0_2_ + 0 + 7906758.843360975 + (-17935138.265041463) - ((-0.032233668682316294) + 0.032233668682316294*phi_bar_0_2_2_29_3_) =l= 0 ;
c16_553__hi.. 0 + 0 + 5272287.502110102 - ((-0.0065706216861990876) + 5272287.5086807236*phi_bar_0_2_2_32_0_) =l= 0 ;
c16_554__hi.. 79084.31253165153*x_0_2_ + 50567.58843360975*y_0_2_ + (-67225012.70906165) - ((-0.08389658276083085) + 0.08389658276083085*phi_bar_0_2_2_32_1_) =l= 0 ;
c16_555__hi.. 0 + 15000*y_0_2_ + (-5272287.502110102) + (-1241568.7468348464) - ((-0.008136628444147817) + 0.008136628444147817*phi_bar_0_2_2_32_2_) =l= 0 ;
c16_556__hi.. (-79084.31253165153)*x_0_2_ + (-35567.58843360975)*y_0_2_ + 65983443.962226808 - ((-0.08234035320905891) + 53384021.971019134*phi_bar_0_2_2_32_3_) =l= 0 ;
c16_557__hi.. 0 + 0 + 5393876.0995850405 - ((-0.0067221522457604948) + 5393876.1063071927*phi_bar_0_2_2_33_0_) =l= 0 ;
c16_558__hi.. 55084.312531651536*x_0_2_ + 50567.58843360975*y_0_2_ + (-48094198.559684098) - ((-0.060030888843694716) + 0.060030888843694716*phi_bar_0_2_2_33_1_) =l= 0 ;
c16_559__hi.. (-24000)*x_0_2_ + 0 + (-5393876.0995850405) + 19130814.149377562 - ((-0.030593960677042245) + 9564388.474316729*phi_bar_0_2_2_33_2_) =l= 0 ;
c16_560__hi.. (-79084.31253165153)*x_0_2_ + (-50567.58843360975)*y_0_2_ + 67225012.70906165 - ((-0.08389658276083085) + 55110531.6542342*phi_bar_0_2_2_33_3_) =l= 0 ;
c16_561__hi.. 0 + 15000*y_0_2_ + (-3672287.5021101017) + (-1241568.7468348464) - ((-0.006142618312167917) + 0.006142618312167917*phi_bar_0_2_2_34_0_) =l= 0 ;
c16_562__hi.. (-24000)*x_0_2_ + 0 + (-3793876.0995850405) + 19130814.149377562 - ((-0.028599950545062345) + 11164388.472322719*phi_bar_0_2_2_34_1_) =l= 0 ;
c16_563__hi.. 0 + (-15000)*y_0_2_ + 5272287.502110102 + 1241568.7468348464 - ((-0.008136628444147817) + 6998797.1919055628*phi_bar_0_2_2_34_2_) =l= 0 ;
c16_564__hi.. 24000*x_0_2_ + 0 + 5393876.0995850405 + (-19130814.149377562) - ((-0.030593960677042245) + 0.030593960677042245*phi_bar_0_2_2_34_3_) =l= 0 ;
c16_565__hi.. 0 + 0 + 6593973.752743134 - ((-0.00821778154561208) + 6593973.760960916*phi_bar_0_2_2_37_0_) =l= 0 ;
c16_566__hi.. 76084.31253165153*x_0_2_ + 22067.58843360975*y_0_2_ + (-62474680.32140325) - ((-0.07795819433970159) + 0.07795819433970159*phi_bar_0_2_2_37_1_) =l= 0 ;
c16_567__hi.. 0 + 19500*y_0_2_ + (-6593973.752743134) + (-1614039.3708853005) - ((-0.01025359033094543) + 0.01025359033094543*phi_bar_0_2_2_37_2_) =l= 0 ;
c16_568__hi.. (-76084.31253165153)*x_0_2_ + (-2567.5884336097515)*y_0_2_ + 60860640.95051795 - ((-0.075942833717215358) + 47715917.59705871*phi_bar_0_2_2_37_3_) =l= 0 ;
c16_569__hi.. 0 + 0 + 2353876.0995850405 - ((-0.0029335329949986859) + 2353876.1025185734*phi_bar_0_2_2_38_0_) =l= 0 ;
c16_570__hi.. 52084.312531651536*x_0_2_ + 22067.58843360975*y_0_2_ + (-43343866.172025695) - ((-0.054088063886609208) + 0.054088063886609208*phi_bar_0_2_2_38_1_) =l= 0 ;
c16_571__hi.. (-24000)*x_0_2_ + 0 + (-2353876.0995850405) + 19130814.149377562 - ((-0.026805341426280434) + 12604388.470528109*phi_bar_0_2_2_38_2_) =l= 0 ;
c16_572__hi.. (-76084.31253165153)*x_0_2_ + (-22067.58843360975)*y_0_2_ + 62474680.32140325 - ((-0.07795819433970159) + 49960380.18523055*phi_bar_0_2_2_38_3_) =l= 0 ;
c16_573__hi.. 0 + 19500*y_0_2_ + (-4513973.752743133) + (-1614039.3708853005) - ((-0.0076613771593715607) + 0.0076613771593715607*phi_bar_0_2_2_39_0_) =l= 0 ;
c16_574__hi.. (-24000)*x_0_2_ + 0 + (-273876.09958504036) + 19130814.149377562 - ((-0.024213128254706565) + 14684388.467935896*phi_bar_0_2_2_39_1_) =l= 0 ;
c16_575__hi.. 0 + (-19500)*y_0_2_ + 6593973.752743134 + 1614039.3708853005 - ((-0.01025359033094543) + 8838436.349153205*phi_bar_0_2_2_39_2_) =l= 0 ;
c16_576__hi.. 24000*x_0_2_ + 0 + 2353876.0995850405 + (-19130814.149377562) - ((-0.026805341426280434) + 0.026805341426280434*phi_bar_0_2_2_39_3_) =l= 0 ;
c17_19_1__hi.. beta_0_1_0_2_ - (5 - (phi_bar_0_1_0_2_0_ + phi_bar_0_1_0_2_1_ + phi_bar_0_1_0_2_2_ + phi_bar_0_1_0_2_3_ + omega_0_1_0_2_)) =l= 0 ;
c17_19_2__hi.. 5 - (phi_bar_0_1_0_2_0_ + phi_bar_0_1_0_2_1_ + phi_bar_0_1_0_2_2_ + phi_bar_0_1_0_2_3_ + omega_0_1_0_2_) + (-5)*beta_0_1_0_2_ =l= 0 ;
c17_19_3__hi.. beta_0_1_0_3_ - (5 - (phi_bar_0_1_0_3_0_ + phi_bar_0_1_0_3_1_ + phi_bar_0_1_0_3_2_ + phi_bar_0_1_0_3_3_ + omega_0_1_0_3_)) =l= 0 ;
c17_19_4__hi.. 5 - (phi_bar_0_1_0_3_0_ + phi_bar_0_1_0_3_1_ + phi_bar_0_1_0_3_2_ + phi_bar_0_1_0_3_3_ + omega_0_1_0_3_) + (-5)*beta_0_1_0_3_ =l= 0 ;
c17_19_5__hi.. beta_0_1_0_4_ - (5 - (phi_bar_0_1_0_4_0_ + phi_bar_0_1_0_4_1_ + phi_bar_0_1_0_4_2_ + phi_bar_0_1_0_4_3_ + omega_0_1_0_4_)) =l= 0 ;
c17_19_6__hi.. 5 - (phi_bar_0_1_0_4_0_ + phi_bar_0_1_0_4_1_ + phi_bar_0_1_0_4_2_ + phi_bar_0_1_0_4_3_ + omega_0_1_0_4_) + (-5)*beta_0_1_0_4_ =l= 0 ;
c17_19_7__hi.. beta_0_1_0_6_ - (5 - (phi_bar_0_1_0_6_0_ + phi_bar_0_1_0_6_1_ + phi_bar_0_1_0_6_2_ + phi_bar_0_1_0_6_3_ + omega_0_1_0_6_)) =l= 0 ;
c17_19_8__hi.. 5 - (phi_bar_0_1_0_6_0_ + phi_bar_0_1_0_6_1_ + phi_bar_0_1_0_6_2_ + phi_bar_0_1_0_6_3_ + omega_0_1_0_6_) + (-5)*beta_0_1_0_6_ =l= 0 ;
c17_19_9__hi.. beta_0_1_0_7_ - (5 - (phi_bar_0_1_0_7_0_ + phi_bar_0_1_0_7_1_ + phi_bar_0_1_0_7_2_ + phi_bar_0_1_0_7_3_ + omega_0_1_0_7_)) =l= 0 ;
c17_19_10__hi.. 5 - (phi_bar_0_1_0_7_0_ + phi_bar_0_1_0_7_1_ + phi_bar_0_1_0_7_2_ + phi_bar_0_1_0_7_3_ + omega_0_1_0_7_) + (-5)*beta_0_1_0_7_ =l= 0 ;
c17_19_11__hi.. beta_0_1_0_9_ - (5 - (phi_bar_0_1_0_9_0_ + phi_bar_0_1_0_9_1_ + phi_bar_0_1_0_9_2_ + phi_bar_0_1_0_9_3_ + omega_0_1_0_9_)) =l= 0 ;
c17_19_12__hi.. 5 - (phi_bar_0_1_0_9_0_ + phi_bar_0_1_0_9_1_ + phi_bar_0_1_0_9_2_ + phi_bar_0_1_0_9_3_ + omega_0_1_0_9_) + (-5)*beta_0_1_0_9_ =l= 0 ;
c17_19_13__hi.. beta_0_1_0_11_ - (5 - (phi_bar_0_1_0_11_0_ + phi_bar_0_1_0_11_1_ + phi_bar_0_1_0_11_2_ + phi_bar_0_1_0_11_3_ + omega_0_1_0_11_)) =l= 0 ;
c17_19_14__hi.. 5 - (phi_bar_0_1_0_11_0_ + phi_bar_0_1_0_11_1_ + phi_bar_0_1_0_11_2_ + phi_bar_0_1_0_11_3_ + omega_0_1_0_11_) + (-5)*beta_0_1_0_11_ =l= 0 ;
c17_19_15__hi.. beta_0_1_0_12_ - (5 - (phi_bar_0_1_0_12_0_ + phi_bar_0_1_0_12_1_ + phi_bar_0_1_0_12_2_ + phi_bar_0_1_0_12_3_ + omega_0_1_0_12_)) =l= 0 ;
c17_19_16__hi.. 5 - (phi_bar_0_1_0_12_0_ + phi_bar_0_1_0_12_1_ + phi_bar_0_1_0_12_2_ + phi_bar_0_1_0_12_3_ + omega_0_1_0_12_) + (-5)*beta_0_1_0_12_ =l= 0 ;
c17_19_17__hi.. beta_0_1_0_14_ - (5 - (phi_bar_0_1_0_14_0_ + phi_bar_0_1_0_14_1_ + phi_bar_0_1_0_14_2_ + phi_bar_0_1_0_14_3_ + omega_0_1_0_14_)) =l= 0 ;
c17_19_18__hi.. 5 - (phi_bar_0_1_0_14_0_ + phi_bar_0_1_0_14_1_ + phi_bar_0_1_0_14_2_ + phi_bar_0_1_0_14_3_ + omega_0_1_0_14_) + (-5)*beta_0_1_0_14_ =l= 0 ;
c17_19_19__hi.. beta_0_1_0_16_ - (5 - (phi_bar_0_1_0_16_0_ + phi_bar_0_1_0_16_1_ + phi_bar_0_1_0_16_2_ + phi_bar_0_1_0_16_3_ + omega_0_1_0_16_)) =l= 0 ;
c17_19_20__hi.. 5 - (phi_bar_0_1_0_16_0_ + phi_bar_0_1_0_16_1_ + phi_bar_0_1_0_16_2_ + phi_bar_0_1_0_16_3_ + omega_0_1_0_16_) + (-5)*beta_0_1_0_16_ =l= 0 ;
c17_19_21__hi.. beta_0_1_0_17_ - (5 - (phi_bar_0_1_0_17_0_ + phi_bar_0_1_0_17_1_ + phi_bar_0_1_0_17_2_ + phi_bar_0_1_0_17_3_ + omega_0_1_0_17_)) =l= 0 ;
c17_19_22__hi.. 5 - (phi_bar_0_1_0_17_0_ + phi_bar_0_1_0_17_1_ + phi_bar_0_1_0_17_2_ + phi_bar_0_1_0_17_3_ + omega_0_1_0_17_) + (-5)*beta_0_1_0_17_ =l= 0 ;
c17_19_23__hi.. beta_0_1_0_19_ - (5 - (phi_bar_0_1_0_19_0_ + phi_bar_0_1_0_19_1_ + phi_bar_0_1_0_19_2_ + phi_bar_0_1_0_19_3_ + omega_0_1_0_19_)) =l= 0 ;
c17_19_24__hi.. 5 - (phi_bar_0_1_0_19_0_ + phi_bar_0_1_0_19_1_ + phi_bar_0_1_0_19_2_ + phi_bar_0_1_0_19_3_ + omega_0_1_0_19_) + (-5)*beta_0_1_0_19_ =l= 0 ;
c17_19_25__hi.. beta_0_1_0_22_ - (5 - (phi_bar_0_1_0_22_0_ + phi_bar_0_1_0_22_1_ + phi_bar_0_1_0_22_2_ + phi_bar_0_1_0_22_3_ + omega_0_1_0_22_)) =l= 0 ;
c17_19_26__hi.. 5 - (phi_bar_0_1_0_22_0_ + phi_bar_0_1_0_22_1_ + phi_bar_0_1_0_22_2_ + phi_bar_0_1_0_22_3_ + omega_0_1_0_22_) + (-5)*beta_0_1_0_22_ =l= 0 ;
c17_19_27__hi.. beta_0_1_0_23_ - (5 - (phi_bar_0_1_0_23_0_ + phi_bar_0_1_0_23_1_ + phi_bar_0_1_0_23_2_ + phi_bar_0_1_0_23_3_ + omega_0_1_0_23_)) =l= 0 ;
c17_19_28__hi.. 5 - (phi_bar_0_1_0_23_0_ + phi_bar_0_1_0_23_1_ + phi_bar_0_1_0_23_2_ + phi_bar_0_1_0_23_3_ + omega_0_1_0_23_) + (-5)*beta_0_1_0_23_ =l= 0 ;
c17_19_29__hi.. beta_0_1_0_24_ - (5 - (phi_bar_0_1_0_24_0_ + phi_bar_0_1_0_24_1_ + phi_bar_0_1_0_24_2_ + phi_bar_0_1_0_24_3_ + omega_0_1_0_24_)) =l= 0 ;
c17_19_30__hi.. 5 - (phi_bar_0_1_0_24_0_ + phi_bar_0_1_0_24_1_ + phi_bar_0_1_0_24_2_ + phi_bar_0_1_0_24_3_ + omega_0_1_0_24_) + (-5)*beta_0_1_0_24_ =l= 0 ;
c17_19_31__hi.. beta_0_1_0_26_ - (5 - (phi_bar_0_1_0_26_0_ + phi_bar_0_1_0_26_1_ + phi_bar_0_1_0_26_2_ + phi_bar_0_1_0_26_3_ + omega_0_1_0_26_)) =l= 0 ;
c17_19_32__hi.. 5 - (phi_bar_0_1_0_26_0_ + phi_bar_0_1_0_26_1_ + phi_bar_0_1_0_26_2_ + phi_bar_0_1_0_26_3_ + omega_0_1_0_26_) + (-5)*beta_0_1_0_26_ =l= 0 ;
c17_19_33__hi.. beta_0_1_0_27_ - (5 - (phi_bar_0_1_0_27_0_ + phi_bar_0_1_0_27_1_ + phi_bar_0_1_0_27_2_ + phi_bar_0_1_0_27_3_ + omega_0_1_0_27_)) =l= 0 ;
c17_19_34__hi.. 5 - (phi_bar_0_1_0_27_0_ + phi_bar_0_1_0_27_1_ + phi_bar_0_1_0_27_2_ + phi_bar_0_1_0_27_3_ + omega_0_1_0_27_) + (-5)*beta_0_1_0_27_ =l= 0 ;
c17_19_35__hi.. beta_0_1_0_29_ - (5 - (phi_bar_0_1_0_29_0_ + phi_bar_0_1_0_29_1_ + phi_bar_0_1_0_29_2_ + phi_bar_0_1_0_29_3_ + omega_0_1_0_29_)) =l= 0 ;
c17_19_36__hi.. 5 - (phi_bar_0_1_0_29_0_ + phi_bar_0_1_0_29_1_ + phi_bar_0_1_0_29_2_ + phi_bar_0_1_0_29_3_ + omega_0_1_0_29_) + (-5)*beta_0_1_0_29_ =l= 0 ;
c17_19_37__hi.. beta_0_1_0_31_ - (5 - (phi_bar_0_1_0_31_0_ + phi_bar_0_1_0_31_1_ + phi_bar_0_1_0_31_2_ + phi_bar_0_1_0_31_3_ + omega_0_1_0_31_)) =l= 0 ;
c17_19_38__hi.. 5 - (phi_bar_0_1_0_31_0_ + phi_bar_0_1_0_31_1_ + phi_bar_0_1_0_31_2_ + phi_bar_0_1_0_31_3_ + omega_0_1_0_31_) + (-5)*beta_0_1_0_31_ =l= 0 ;
c17_19_39__hi.. beta_0_1_0_32_ - (5 - (phi_bar_0_1_0_32_0_ + phi_bar_0_1_0_32_1_ + phi_bar_0_1_0_32_2_ + phi_bar_0_1_0_32_3_ + omega_0_1_0_32_)) =l= 0 ;
c17_19_40__hi.. 5 - (phi_bar_0_1_0_32_0_ + phi_bar_0_1_0_32_1_ + phi_bar_0_1_0_32_2_ + phi_bar_0_1_0_32_3_ + omega_0_1_0_32_) + (-5)*beta_0_1_0_32_ =l= 0 ;
c17_19_41__hi.. beta_0_1_0_34_ - (5 - (phi_bar_0_1_0_34_0_ + phi_bar_0_1_0_34_1_ + phi_bar_0_1_0_34_2_ + phi_bar_0_1_0_34_3_ + omega_0_1_0_34_)) =l= 0 ;
c17_19_42__hi.. 5 - (phi_bar_0_1_0_34_0_ + phi_bar_0_1_0_34_1_ + phi_bar_0_1_0_34_2_ + phi_bar_0_1_0_34_3_ + omega_0_1_0_34_) + (-5)*beta_0_1_0_34_ =l= 0 ;
c17_19_43__hi.. beta_0_1_0_36_ - (5 - (phi_bar_0_1_0_36_0_ + phi_bar_0_1_0_36_1_ + phi_bar_0_1_0_36_2_ + phi_bar_0_1_0_36_3_ + omega_0_1_0_36_)) =l= 0 ;
c17_19_44__hi.. 5 - (phi_bar_0_1_0_36_0_ + phi_bar_0_1_0_36_1_ + phi_bar_0_1_0_36_2_ + phi_bar_0_1_0_36_3_ + omega_0_1_0_36_) + (-5)*beta_0_1_0_36_ =l= 0 ;
c17_19_45__hi.. beta_0_1_0_37_ - (5 - (phi_bar_0_1_0_37_0_ + phi_bar_0_1_0_37_1_ + phi_bar_0_1_0_37_2_ + phi_bar_0_1_0_37_3_ + omega_0_1_0_37_)) =l= 0 ;
c17_19_46__hi.. 5 - (phi_bar_0_1_0_37_0_ + phi_bar_0_1_0_37_1_ + phi_bar_0_1_0_37_2_ + phi_bar_0_1_0_37_3_ + omega_0_1_0_37_) + (-5)*beta_0_1_0_37_ =l= 0 ;
c17_19_47__hi.. beta_0_1_0_39_ - (5 - (phi_bar_0_1_0_39_0_ + phi_bar_0_1_0_39_1_ + phi_bar_0_1_0_39_2_ + phi_bar_0_1_0_39_3_ + omega_0_1_0_39_)) =l= 0 ;
c17_19_48__hi.. 5 - (phi_bar_0_1_0_39_0_ + phi_bar_0_1_0_39_1_ + phi_bar_0_1_0_39_2_ + phi_bar_0_1_0_39_3_ + omega_0_1_0_39_) + (-5)*beta_0_1_0_39_ =l= 0 ;
c17_19_49__hi.. beta_0_1_1_2_ - (5 - (phi_bar_0_1_1_2_0_ + phi_bar_0_1_1_2_1_ + phi_bar_0_1_1_2_2_ + phi_bar_0_1_1_2_3_ + omega_0_1_1_2_)) =l= 0 ;
c17_19_50__hi.. 5 - (phi_bar_0_1_1_2_0_ + phi_bar_0_1_1_2_1_ + phi_bar_0_1_1_2_2_ + phi_bar_0_1_1_2_3_ + omega_0_1_1_2_) + (-5)*beta_0_1_1_2_ =l= 0 ;
c17_19_51__hi.. beta_0_1_1_3_ - (5 - (phi_bar_0_1_1_3_0_ + phi_bar_0_1_1_3_1_ + phi_bar_0_1_1_3_2_ + phi_bar_0_1_1_3_3_ + omega_0_1_1_3_)) =l= 0 ;
c17_19_52__hi.. 5 - (phi_bar_0_1_1_3_0_ + phi_bar_0_1_1_3_1_ + phi_bar_0_1_1_3_2_ + phi_bar_0_1_1_3_3_ + omega_0_1_1_3_) + (-5)*beta_0_1_1_3_ =l= 0 ;
c17_19_53__hi.. beta_0_1_1_4_ - (5 - (phi_bar_0_1_1_4_0_ + phi_bar_0_1_1_4_1_ + phi_bar_0_1_1_4_2_ + phi_bar_0_1_1_4_3_ + omega_0_1_1_4_)) =l= 0 ;
c17_19_54__hi.. 5 - (phi_bar_0_1_1_4_0_ + phi_bar_0_1_1_4_1_ + phi_bar_0_1_1_4_2_ + phi_bar_0_1_1_4_3_ + omega_0_1_1_4_) + (-5)*beta_0_1_1_4_ =l= 0 ;
c17_19_55__hi.. beta_0_1_1_7_ - (5 - (phi_bar_0_1_1_7_0_ + phi_bar_0_1_1_7_1_ + phi_bar_0_1_1_7_2_ + phi_bar_0_1_1_7_3_ + omega_0_1_1_7_)) =l= 0 ;
c17_19_56__hi.. 5 - (phi_bar_0_1_1_7_0_ + phi_bar_0_1_1_7_1_ + phi_bar_0_1_1_7_2_ + phi_bar_0_1_1_7_3_ + omega_0_1_1_7_) + (-5)*beta_0_1_1_7_ =l= 0 ;
c17_19_57__hi.. beta_0_1_1_8_ - (5 - (phi_bar_0_1_1_8_0_ + phi_bar_0_1_1_8_1_ + phi_bar_0_1_1_8_2_ + phi_bar_0_1_1_8_3_ + omega_0_1_1_8_)) =l= 0 ;
c17_19_58__hi.. 5 - (phi_bar_0_1_1_8_0_ + phi_bar_0_1_1_8_1_ + phi_bar_0_1_1_8_2_ + phi_bar_0_1_1_8_3_ + omega_0_1_1_8_) + (-5)*beta_0_1_1_8_ =l= 0 ;
c17_19_59__hi.. beta_0_1_1_9_ - (5 - (phi_bar_0_1_1_9_0_ + phi_bar_0_1_1_9_1_ + phi_bar_0_1_1_9_2_ + phi_bar_0_1_1_9_3_ + omega_0_1_1_9_)) =l= 0 ;
c17_19_60__hi.. 5 - (phi_bar_0_1_1_9_0_ + phi_bar_0_1_1_9_1_ + phi_bar_0_1_1_9_2_ + phi_bar_0_1_1_9_3_ + omega_0_1_1_9_) + (-5)*beta_0_1_1_9_ =l= 0 ;
c17_19_61__hi.. beta_0_1_1_12_ - (5 - (phi_bar_0_1_1_12_0_ + phi_bar_0_1_1_12_1_ + phi_bar_0_1_1_12_2_ + phi_bar_0_1_1_12_3_ + omega_0_1_1_12_)) =l= 0 ;
c17_19_62__hi.. 5 - (phi_bar_0_1_1_12_0_ + phi_bar_0_1_1_12_1_ + phi_bar_0_1_1_12_2_ + phi_bar_0_1_1_12_3_ + omega_0_1_1_12_) + (-5)*beta_0_1_1_12_ =l= 0 ;
c17_19_63__hi.. beta_0_1_1_13_ - (5 - (phi_bar_0_1_1_13_0_ + phi_bar_0_1_1_13_1_ + phi_bar_0_1_1_13_2_ + phi_bar_0_1_1_13_3_ + omega_0_1_1_13_)) =l= 0 ;
c17_19_64__hi.. 5 - (phi_bar_0_1_1_13_0_ + phi_bar_0_1_1_13_1_ + phi_bar_0_1_1_13_2_ + phi_bar_0_1_1_13_3_ + omega_0_1_1_13_) + (-5)*beta_0_1_1_13_ =l= 0 ;
c17_19_65__hi.. beta_0_1_1_14_ - (5 - (phi_bar_0_1_1_14_0_ + phi_bar_0_1_1_14_1_ + phi_bar_0_1_1_14_2_ + phi_bar_0_1_1_14_3_ + omega_0_1_1_14_)) =l= 0 ;
c17_19_66__hi.. 5 - (phi_bar_0_1_1_14_0_ + phi_bar_0_1_1_14_1_ + phi_bar_0_1_1_14_2_ + phi_bar_0_1_1_14_3_ + omega_0_1_1_14_) + (-5)*beta_0_1_1_14_ =l= 0 ;
c17_19_67__hi.. beta_0_1_1_17_ - (5 - (phi_bar_0_1_1_17_0_ + phi_bar_0_1_1_17_1_ + phi_bar_0_1_1_17_2_ + phi_bar_0_1_1_17_3_ + omega_0_1_1_17_)) =l= 0 ;
c17_19_68__hi.. 5 - (phi_bar_0_1_1_17_0_ + phi_bar_0_1_1_17_1_ + phi_bar_0_1_1_17_2_ + phi_bar_0_1_1_17_3_ + omega_0_1_1_17_) + (-5)*beta_0_1_1_17_ =l= 0 ;
c17_19_69__hi.. beta_0_1_1_18_ - (5 - (phi_bar_0_1_1_18_0_ + phi_bar_0_1_1_18_1_ + phi_bar_0_1_1_18_2_ + phi_bar_0_1_1_18_3_ + omega_0_1_1_18_)) =l= 0 ;
c17_19_70__hi.. 5 - (phi_bar_0_1_1_18_0_ + phi_bar_0_1_1_18_1_ + phi_bar_0_1_1_18_2_ + phi_bar_0_1_1_18_3_ + omega_0_1_1_18_) + (-5)*beta_0_1_1_18_ =l= 0 ;
c17_19_71__hi.. beta_0_1_1_19_ - (5 - (phi_bar_0_1_1_19_0_ + phi_bar_0_1_1_19_1_ + phi_bar_0_1_1_19_2_ + phi_bar_0_1_1_19_3_ + omega_0_1_1_19_)) =l= 0 ;
c17_19_72__hi.. 5 - (phi_bar_0_1_1_19_0_ + phi_bar_0_1_1_19_1_ + phi_bar_0_1_1_19_2_ + phi_bar_0_1_1_19_3_ + omega_0_1_1_19_) + (-5)*beta_0_1_1_19_ =l= 0 ;
c17_19_73__hi.. beta_0_1_1_22_ - (5 - (phi_bar_0_1_1_22_0_ + phi_bar_0_1_1_22_1_ + phi_bar_0_1_1_22_2_ + phi_bar_0_1_1_22_3_ + omega_0_1_1_22_)) =l= 0 ;
c17_19_74__hi.. 5 - (phi_bar_0_1_1_22_0_ + phi_bar_0_1_1_22_1_ + phi_bar_0_1_1_22_2_ + phi_bar_0_1_1_22_3_ + omega_0_1_1_22_) + (-5)*beta_0_1_1_22_ =l= 0 ;
c17_19_75__hi.. beta_0_1_1_23_ - (5 - (phi_bar_0_1_1_23_0_ + phi_bar_0_1_1_23_1_ + phi_bar_0_1_1_23_2_ + phi_bar_0_1_1_23_3_ + omega_0_1_1_23_)) =l= 0 ;
c17_19_76__hi.. 5 - (phi_bar_0_1_1_23_0_ + phi_bar_0_1_1_23_1_ + phi_bar_0_1_1_23_2_ + phi_bar_0_1_1_23_3_ + omega_0_1_1_23_) + (-5)*beta_0_1_1_23_ =l= 0 ;
c17_19_77__hi.. beta_0_1_1_24_ - (5 - (phi_bar_0_1_1_24_0_ + phi_bar_0_1_1_24_1_ + phi_bar_0_1_1_24_2_ + phi_bar_0_1_1_24_3_ + omega_0_1_1_24_)) =l= 0 ;
c17_19_78__hi.. 5 - (phi_bar_0_1_1_24_0_ + phi_bar_0_1_1_24_1_ + phi_bar_0_1_1_24_2_ + phi_bar_0_1_1_24_3_ + omega_0_1_1_24_) + (-5)*beta_0_1_1_24_ =l= 0 ;
c17_19_79__hi.. beta_0_1_1_27_ - (5 - (phi_bar_0_1_1_27_0_ + phi_bar_0_1_1_27_1_ + phi_bar_0_1_1_27_2_ + phi_bar_0_1_1_27_3_ + omega_0_1_1_27_)) =l= 0 ;
c17_19_80__hi.. 5 - (phi_bar_0_1_1_27_0_ + phi_bar_0_1_1_27_1_ + phi_bar_0_1_1_27_2_ + phi_bar_0_1_1_27_3_ + omega_0_1_1_27_) + (-5)*beta_0_1_1_27_ =l= 0 ;
c17_19_81__hi.. beta_0_1_1_28_ - (5 - (phi_bar_0_1_1_28_0_ + phi_bar_0_1_1_28_1_ + phi_bar_0_1_1_28_2_ + phi_bar_0_1_1_28_3_ + omega_0_1_1_28_)) =l= 0 ;
c17_19_82__hi.. 5 - (phi_bar_0_1_1_28_0_ + phi_bar_0_1_1_28_1_ + phi_bar_0_1_1_28_2_ + phi_bar_0_1_1_28_3_ + omega_0_1_1_28_) + (-5)*beta_0_1_1_28_ =l= 0 ;
c17_19_83__hi.. beta_0_1_1_29_ - (5 - (phi_bar_0_1_1_29_0_ + phi_bar_0_1_1_29_1_ + phi_bar_0_1_1_29_2_ + phi_bar_0_1_1_29_3_ + omega_0_1_1_29_)) =l= 0 ;
c17_19_84__hi.. 5 - (phi_bar_0_1_1_29_0_ + phi_bar_0_1_1_29_1_ + phi_bar_0_1_1_29_2_ + phi_bar_0_1_1_29_3_ + omega_0_1_1_29_) + (-5)*beta_0_1_1_29_ =l= 0 ;
c17_19_85__hi.. beta_0_1_1_32_ - (5 - (phi_bar_0_1_1_32_0_ + phi_bar_0_1_1_32_1_ + phi_bar_0_1_1_32_2_ + phi_bar_0_1_1_32_3_ + omega_0_1_1_32_)) =l= 0 ;
c17_19_86__hi.. 5 - (phi_bar_0_1_1_32_0_ + phi_bar_0_1_1_32_1_ + phi_bar_0_1_1_32_2_ + phi_bar_0_1_1_32_3_ + omega_0_1_1_32_) + (-5)*beta_0_1_1_32_ =l= 0 ;
c17_19_87__hi.. beta_0_1_1_33_ - (5 - (phi_bar_0_1_1_33_0_ + phi_bar_0_1_1_33_1_ + phi_bar_0_1_1_33_2_ + phi_bar_0_1_1_33_3_ + omega_0_1_1_33_)) =l= 0 ;
c17_19_88__hi.. 5 - (phi_bar_0_1_1_33_0_ + phi_bar_0_1_1_33_1_ + phi_bar_0_1_1_33_2_ + phi_bar_0_1_1_33_3_ + omega_0_1_1_33_) + (-5)*beta_0_1_1_33_ =l= 0 ;
c17_19_89__hi.. beta_0_1_1_34_ - (5 - (phi_bar_0_1_1_34_0_ + phi_bar_0_1_1_34_1_ + phi_bar_0_1_1_34_2_ + phi_bar_0_1_1_34_3_ + omega_0_1_1_34_)) =l= 0 ;
c17_19_90__hi.. 5 - (phi_bar_0_1_1_34_0_ + phi_bar_0_1_1_34_1_ + phi_bar_0_1_1_34_2_ + phi_bar_0_1_1_34_3_ + omega_0_1_1_34_) + (-5)*beta_0_1_1_34_ =l= 0 ;
c17_19_91__hi.. beta_0_1_1_37_ - (5 - (phi_bar_0_1_1_37_0_ + phi_bar_0_1_1_37_1_ + phi_bar_0_1_1_37_2_ + phi_bar_0_1_1_37_3_ + omega_0_1_1_37_)) =l= 0 ;
c17_19_92__hi.. 5 - (phi_bar_0_1_1_37_0_ + phi_bar_0_1_1_37_1_ + phi_bar_0_1_1_37_2_ + phi_bar_0_1_1_37_3_ + omega_0_1_1_37_) + (-5)*beta_0_1_1_37_ =l= 0 ;
c17_19_93__hi.. beta_0_1_1_38_ - (5 - (phi_bar_0_1_1_38_0_ + phi_bar_0_1_1_38_1_ + phi_bar_0_1_1_38_2_ + phi_bar_0_1_1_38_3_ + omega_0_1_1_38_)) =l= 0 ;
c17_19_94__hi.. 5 - (phi_bar_0_1_1_38_0_ + phi_bar_0_1_1_38_1_ + phi_bar_0_1_1_38_2_ + phi_bar_0_1_1_38_3_ + omega_0_1_1_38_) + (-5)*beta_0_1_1_38_ =l= 0 ;
c17_19_95__hi.. beta_0_1_1_39_ - (5 - (phi_bar_0_1_1_39_0_ + phi_bar_0_1_1_39_1_ + phi_bar_0_1_1_39_2_ + phi_bar_0_1_1_39_3_ + omega_0_1_1_39_)) =l= 0 ;
c17_19_96__hi.. 5 - (phi_bar_0_1_1_39_0_ + phi_bar_0_1_1_39_1_ + phi_bar_0_1_1_39_2_ + phi_bar_0_1_1_39_3_ + omega_0_1_1_39_) + (-5)*beta_0_1_1_39_ =l= 0 ;
c17_19_97__hi.. beta_0_1_2_2_ - (5 - (phi_bar_0_1_2_2_0_ + phi_bar_0_1_2_2_1_ + phi_bar_0_1_2_2_2_ + phi_bar_0_1_2_2_3_ + omega_0_1_2_2_)) =l= 0 ;
c17_19_98__hi.. 5 - (phi_bar_0_1_2_2_0_ + phi_bar_0_1_2_2_1_ + phi_bar_0_1_2_2_2_ + phi_bar_0_1_2_2_3_ + omega_0_1_2_2_) + (-5)*beta_0_1_2_2_ =l= 0 ;
c17_19_99__hi.. beta_0_1_2_3_ - (5 - (phi_bar_0_1_2_3_0_ + phi_bar_0_1_2_3_1_ + phi_bar_0_1_2_3_2_ + phi_bar_0_1_2_3_3_ + omega_0_1_2_3_)) =l= 0 ;
c17_19_100__hi.. 5 - (phi_bar_0_1_2_3_0_ + phi_bar_0_1_2_3_1_ + phi_bar_0_1_2_3_2_ + phi_bar_0_1_2_3_3_ + omega_0_1_2_3_) + (-5)*beta_0_1_2_3_ =l= 0 ;
c17_19_101__hi.. beta_0_1_2_4_ - (5 - (phi_bar_0_1_2_4_0_ + phi_bar_0_1_2_4_1_ + phi_bar_0_1_2_4_2_ + phi_bar_0_1_2_4_3_ + omega_0_1_2_4_)) =l= 0 ;
c17_19_102__hi.. 5 - (phi_bar_0_1_2_4_0_ + phi_bar_0_1_2_4_1_ + phi_bar_0_1_2_4_2_ + phi_bar_0_1_2_4_3_ + omega_0_1_2_4_) + (-5)*beta_0_1_2_4_ =l= 0 ;
c17_19_103__hi.. beta_0_1_2_7_ - (5 - (phi_bar_0_1_2_7_0_ + phi_bar_0_1_2_7_1_ + phi_bar_0_1_2_7_2_ + phi_bar_0_1_2_7_3_ + omega_0_1_2_7_)) =l= 0 ;
c17_19_104__hi.. 5 - (phi_bar_0_1_2_7_0_ + phi_bar_0_1_2_7_1_ + phi_bar_0_1_2_7_2_ + phi_bar_0_1_2_7_3_ + omega_0_1_2_7_) + (-5)*beta_0_1_2_7_ =l= 0 ;
c17_19_105__hi.. beta_0_1_2_8_ - (5 - (phi_bar_0_1_2_8_0_ + phi_bar_0_1_2_8_1_ + phi_bar_0_1_2_8_2_ + phi_bar_0_1_2_8_3_ + omega_0_1_2_8_)) =l= 0 ;
c17_19_106__hi.. 5 - (phi_bar_0_1_2_8_0_ + phi_bar_0_1_2_8_1_ + phi_bar_0_1_2_8_2_ + phi_bar_0_1_2_8_3_ + omega_0_1_2_8_) + (-5)*beta_0_1_2_8_ =l= 0 ;
c17_19_107__hi.. beta_0_1_2_9_ - (5 - (phi_bar_0_1_2_9_0_ + phi_bar_0_1_2_9_1_ + phi_bar_0_1_2_9_2_ + phi_bar_0_1_2_9_3_ + omega_0_1_2_9_)) =l= 0 ;
c17_19_108__hi.. 5 - (phi_bar_0_1_2_9_0_ + phi_bar_0_1_2_9_1_ + phi_bar_0_1_2_9_2_ + phi_bar_0_1_2_9_3_ + omega_0_1_2_9_) + (-5)*beta_0_1_2_9_ =l= 0 ;
c17_19_109__hi.. beta_0_1_2_12_ - (5 - (phi_bar_0_1_2_12_0_ + phi_bar_0_1_2_12_1_ + phi_bar_0_1_2_12_2_ + phi_bar_0_1_2_12_3_ + omega_0_1_2_12_)) =l= 0 ;
c17_19_110__hi.. 5 - (phi_bar_0_1_2_12_0_ + phi_bar_0_1_2_12_1_ + phi_bar_0_1_2_12_2_ + phi_bar_0_1_2_12_3_ + omega_0_1_2_12_) + (-5)*beta_0_1_2_12_ =l= 0 ;
c17_19_111__hi.. beta_0_1_2_13_ - (5 - (phi_bar_0_1_2_13_0_ + phi_bar_0_1_2_13_1_ + phi_bar_0_1_2_13_2_ + phi_bar_0_1_2_13_3_ + omega_0_1_2_13_)) =l= 0 ;
c17_19_112__hi.. 5 - (phi_bar_0_1_2_13_0_ + phi_bar_0_1_2_13_1_ + phi_bar_0_1_2_13_2_ + phi_bar_0_1_2_13_3_ + omega_0_1_2_13_) + (-5)*beta_0_1_2_13_ =l= 0 ;
c17_19_113__hi.. beta_0_1_2_14_ - (5 - (phi_bar_0_1_2_14_0_ + phi_bar_0_1_2_14_1_ + phi_bar_0_1_2_14_2_ + phi_bar_0_1_2_14_3_ + omega_0_1_2_14_)) =l= 0 ;
c17_19_114__hi.. 5 - (phi_bar_0_1_2_14_0_ + phi_bar_0_1_2_14_1_ + phi_bar_0_1_2_14_2_ + phi_bar_0_1_2_14_3_ + omega_0_1_2_14_) + (-5)*beta_0_1_2_14_ =l= 0 ;
c17_19_115__hi.. beta_0_1_2_17_ - (5 - (phi_bar_0_1_2_17_0_ + phi_bar_0_1_2_17_1_ + phi_bar_0_1_2_17_2_ + phi_bar_0_1_2_17_3_ + omega_0_1_2_17_)) =l= 0 ;
c17_19_116__hi.. 5 - (phi_bar_0_1_2_17_0_ + phi_bar_0_1_2_17_1_ + phi_bar_0_1_2_17_2_ + phi_bar_0_1_2_17_3_ + omega_0_1_2_17_) + (-5)*beta_0_1_2_17_ =l= 0 ;
c17_19_117__hi.. beta_0_1_2_18_ - (5 - (phi_bar_0_1_2_18_0_ + phi_bar_0_1_2_18_1_ + phi_bar_0_1_2_18_2_ + phi_bar_0_1_2_18_3_ + omega_0_1_2_18_)) =l= 0 ;
c17_19_118__hi.. 5 - (phi_bar_0_1_2_18_0_ + phi_bar_0_1_2_18_1_ + phi_bar_0_1_2_18_2_ + phi_bar_0_1_2_18_3_ + omega_0_1_2_18_) + (-5)*beta_0_1_2_18_ =l= 0 ;
c17_19_119__hi.. beta_0_1_2_19_ - (5 - (phi_bar_0_1_2_19_0_ + phi_bar_0_1_2_19_1_ + phi_bar_0_1_2_19_2_ + phi_bar_0_1_2_19_3_ + omega_0_1_2_19_)) =l= 0 ;
c17_19_120__hi.. 5 - (phi_bar_0_1_2_19_0_ + phi_bar_0_1_2_19_1_ + phi_bar_0_1_2_19_2_ + phi_bar_0_1_2_19_3_ + omega_0_1_2_19_) + (-5)*beta_0_1_2_19_ =l= 0 ;
c17_19_121__hi.. beta_0_1_2_22_ - (5 - (phi_bar_0_1_2_22_0_ + phi_bar_0_1_2_22_1_ + phi_bar_0_1_2_22_2_ + phi_bar_0_1_2_22_3_ + omega_0_1_2_22_)) =l= 0 ;
c17_19_122__hi.. 5 - (phi_bar_0_1_2_22_0_ + phi_bar_0_1_2_22_1_ + phi_bar_0_1_2_22_2_ + phi_bar_0_1_2_22_3_ + omega_0_1_2_22_) + (-5)*beta_0_1_2_22_ =l= 0 ;
c17_19_123__hi.. beta_0_1_2_23_ - (5 - (phi_bar_0_1_2_23_0_ + phi_bar_0_1_2_23_1_ + phi_bar_0_1_2_23_2_ + phi_bar_0_1_2_23_3_ + omega_0_1_2_23_)) =l= 0 ;
c17_19_124__hi.. 5 - (phi_bar_0_1_2_23_0_ + phi_bar_0_1_2_23_1_ + phi_bar_0_1_2_23_2_ + phi_bar_0_1_2_23_3_ + omega_0_1_2_23_) + (-5)*beta_0_1_2_23_ =l= 0 ;
c17_19_125__hi.. beta_0_1_2_24_ - (5 - (phi_bar_0_1_2_24_0_ + phi_bar_0_1_2_24_1_ + phi_bar_0_1_2_24_2_ + phi_bar_0_1_2_24_3_ + omega_0_1_2_24_)) =l= 0 ;
c17_19_126__hi.. 5 - (phi_bar_0_1_2_24_0_ + phi_bar_0_1_2_24_1_ + phi_bar_0_1_2_24_2_ + phi_bar_0_1_2_24_3_ + omega_0_1_2_24_) + (-5)*beta_0_1_2_24_ =l= 0 ;
c17_19_127__hi.. beta_0_1_2_27_ - (5 - (phi_bar_0_1_2_27_0_ + phi_bar_0_1_2_27_1_ + phi_bar_0_1_2_27_2_ + phi_bar_0_1_2_27_3_ + omega_0_1_2_27_)) =l= 0 ;
c17_19_128__hi.. 5 - (phi_bar_0_1_2_27_0_ + phi_bar_0_1_2_27_1_ + phi_bar_0_1_2_27_2_ + phi_bar_0_1_2_27_3_ + omega_0_1_2_27_) + (-5)*beta_0_1_2_27_ =l= 0 ;
c17_19_129__hi.. beta_0_1_2_28_ - (5 - (phi_bar_0_1_2_28_0_ + phi_bar_0_1_2_28_1_ + phi_bar_0_1_2_28_2_ + phi_bar_0_1_2_28_3_ + omega_0_1_2_28_)) =l= 0 ;
c17_19_130__hi.. 5 - (phi_bar_0_1_2_28_0_ + phi_bar_0_1_2_28_1_ + phi_bar_0_1_2_28_2_ + phi_bar_0_1_2_28_3_ + omega_0_1_2_28_) + (-5)*beta_0_1_2_28_ =l= 0 ;
c17_19_131__hi.. beta_0_1_2_29_ - (5 - (phi_bar_0_1_2_29_0_ + phi_bar_0_1_2_29_1_ + phi_bar_0_1_2_29_2_ + phi_bar_0_1_2_29_3_ + omega_0_1_2_29_)) =l= 0 ;
c17_19_132__hi.. 5 - (phi_bar_0_1_2_29_0_ + phi_bar_0_1_2_29_1_ + phi_bar_0_1_2_29_2_ + phi_bar_0_1_2_29_3_ + omega_0_1_2_29_) + (-5)*beta_0_1_2_29_ =l= 0 ;
c17_19_133__hi.. beta_0_1_2_32_ - (5 - (phi_bar_0_1_2_32_0_ + phi_bar_0_1_2_32_1_ + phi_bar_0_1_2_32_2_ + phi_bar_0_1_2_32_3_ + omega_0_1_2_32_)) =l= 0 ;
c17_19_134__hi.. 5 - (phi_bar_0_1_2_32_0_ + phi_bar_0_1_2_32_1_ + phi_bar_0_1_2_32_2_ + phi_bar_0_1_2_32_3_ + omega_0_1_2_32_) + (-5)*beta_0_1_2_32_ =l= 0 ;
c17_19_135__hi.. beta_0_1_2_33_ - (5 - (phi_bar_0_1_2_33_0_ + phi_bar_0_1_2_33_1_ + phi_bar_0_1_2_33_2_ + phi_bar_0_1_2_33_3_ + omega_0_1_2_33_)) =l= 0 ;
c17_19_136__hi.. 5 - (phi_bar_0_1_2_33_0_ + phi_bar_0_1_2_33_1_ + phi_bar_0_1_2_33_2_ + phi_bar_0_1_2_33_3_ + omega_0_1_2_33_) + (-5)*beta_0_1_2_33_ =l= 0 ;
c17_19_137__hi.. beta_0_1_2_34_ - (5 - (phi_bar_0_1_2_34_0_ + phi_bar_0_1_2_34_1_ + phi_bar_0_1_2_34_2_ + phi_bar_0_1_2_34_3_ + omega_0_1_2_34_)) =l= 0 ;
c17_19_138__hi.. 5 - (phi_bar_0_1_2_34_0_ + phi_bar_0_1_2_34_1_ + phi_bar_0_1_2_34_2_ + phi_bar_0_1_2_34_3_ + omega_0_1_2_34_) + (-5)*beta_0_1_2_34_ =l= 0 ;
c17_19_139__hi.. beta_0_1_2_37_ - (5 - (phi_bar_0_1_2_37_0_ + phi_bar_0_1_2_37_1_ + phi_bar_0_1_2_37_2_ + phi_bar_0_1_2_37_3_ + omega_0_1_2_37_)) =l= 0 ;
c17_19_140__hi.. 5 - (phi_bar_0_1_2_37_0_ + phi_bar_0_1_2_37_1_ + phi_bar_0_1_2_37_2_ + phi_bar_0_1_2_37_3_ + omega_0_1_2_37_) + (-5)*beta_0_1_2_37_ =l= 0 ;
c17_19_141__hi.. beta_0_1_2_38_ - (5 - (phi_bar_0_1_2_38_0_ + phi_bar_0_1_2_38_1_ + phi_bar_0_1_2_38_2_ + phi_bar_0_1_2_38_3_ + omega_0_1_2_38_)) =l= 0 ;
c17_19_142__hi.. 5 - (phi_bar_0_1_2_38_0_ + phi_bar_0_1_2_38_1_ + phi_bar_0_1_2_38_2_ + phi_bar_0_1_2_38_3_ + omega_0_1_2_38_) + (-5)*beta_0_1_2_38_ =l= 0 ;
c17_19_143__hi.. beta_0_1_2_39_ - (5 - (phi_bar_0_1_2_39_0_ + phi_bar_0_1_2_39_1_ + phi_bar_0_1_2_39_2_ + phi_bar_0_1_2_39_3_ + omega_0_1_2_39_)) =l= 0 ;
c17_19_144__hi.. 5 - (phi_bar_0_1_2_39_0_ + phi_bar_0_1_2_39_1_ + phi_bar_0_1_2_39_2_ + phi_bar_0_1_2_39_3_ + omega_0_1_2_39_) + (-5)*beta_0_1_2_39_ =l= 0 ;
c17_19_145__hi.. beta_0_2_0_2_ - (5 - (phi_bar_0_2_0_2_0_ + phi_bar_0_2_0_2_1_ + phi_bar_0_2_0_2_2_ + phi_bar_0_2_0_2_3_ + omega_0_2_0_2_)) =l= 0 ;
c17_19_146__hi.. 5 - (phi_bar_0_2_0_2_0_ + phi_bar_0_2_0_2_1_ + phi_bar_0_2_0_2_2_ + phi_bar_0_2_0_2_3_ + omega_0_2_0_2_) + (-5)*beta_0_2_0_2_ =l= 0 ;
c17_19_147__hi.. beta_0_2_0_3_ - (5 - (phi_bar_0_2_0_3_0_ + phi_bar_0_2_0_3_1_ + phi_bar_0_2_0_3_2_ + phi_bar_0_2_0_3_3_ + omega_0_2_0_3_)) =l= 0 ;
c17_19_148__hi.. 5 - (phi_bar_0_2_0_3_0_ + phi_bar_0_2_0_3_1_ + phi_bar_0_2_0_3_2_ + phi_bar_0_2_0_3_3_ + omega_0_2_0_3_) + (-5)*beta_0_2_0_3_ =l= 0 ;
c17_19_149__hi.. beta_0_2_0_4_ - (5 - (phi_bar_0_2_0_4_0_ + phi_bar_0_2_0_4_1_ + phi_bar_0_2_0_4_2_ + phi_bar_0_2_0_4_3_ + omega_0_2_0_4_)) =l= 0 ;
c17_19_150__hi.. 5 - (phi_bar_0_2_0_4_0_ + phi_bar_0_2_0_4_1_ + phi_bar_0_2_0_4_2_ + phi_bar_0_2_0_4_3_ + omega_0_2_0_4_) + (-5)*beta_0_2_0_4_ =l= 0 ;
c17_19_151__hi.. beta_0_2_0_6_ - (5 - (phi_bar_0_2_0_6_0_ + phi_bar_0_2_0_6_1_ + phi_bar_0_2_0_6_2_ + phi_bar_0_2_0_6_3_ + omega_0_2_0_6_)) =l= 0 ;
c17_19_152__hi.. 5 - (phi_bar_0_2_0_6_0_ + phi_bar_0_2_0_6_1_ + phi_bar_0_2_0_6_2_ + phi_bar_0_2_0_6_3_ + omega_0_2_0_6_) + (-5)*beta_0_2_0_6_ =l= 0 ;
c17_19_153__hi.. beta_0_2_0_7_ - (5 - (phi_bar_0_2_0_7_0_ + phi_bar_0_2_0_7_1_ + phi_bar_0_2_0_7_2_ + phi_bar_0_2_0_7_3_ + omega_0_2_0_7_)) =l= 0 ;
c17_19_154__hi.. 5 - (phi_bar_0_2_0_7_0_ + phi_bar_0_2_0_7_1_ + phi_bar_0_2_0_7_2_ + phi_bar_0_2_0_7_3_ + omega_0_2_0_7_) + (-5)*beta_0_2_0_7_ =l= 0 ;
c17_19_155__hi.. beta_0_2_0_9_ - (5 - (phi_bar_0_2_0_9_0_ + phi_bar_0_2_0_9_1_ + phi_bar_0_2_0_9_2_ + phi_bar_0_2_0_9_3_ + omega_0_2_0_9_)) =l= 0 ;
c17_19_156__hi.. 5 - (phi_bar_0_2_0_9_0_ + phi_bar_0_2_0_9_1_ + phi_bar_0_2_0_9_2_ + phi_bar_0_2_0_9_3_ + omega_0_2_0_9_) + (-5)*beta_0_2_0_9_ =l= 0 ;
c17_19_157__hi.. beta_0_2_0_11_ - (5 - (phi_bar_0_2_0_11_0_ + phi_bar_0_2_0_11_1_ + phi_bar_0_2_0_11_2_ + phi_bar_0_2_0_11_3_ + omega_0_2_0_11_)) =l= 0 ;
c17_19_158__hi.. 5 - (phi_bar_0_2_0_11_0_ + phi_bar_0_2_0_11_1_ + phi_bar_0_2_0_11_2_ + phi_bar_0_2_0_11_3_ + omega_0_2_0_11_) + (-5)*beta_0_2_0_11_ =l= 0 ;
c17_19_159__hi.. beta_0_2_0_12_ - (5 - (phi_bar_0_2_0_12_0_ + phi_bar_0_2_0_12_1_ + phi_bar_0_2_0_12_2_ + phi_bar_0_2_0_12_3_ + omega_0_2_0_12_)) =l= 0 ;
c17_19_160__hi.. 5 - (phi_bar_0_2_0_12_0_ + phi_bar_0_2_0_12_1_ + phi_bar_0_2_0_12_2_ + phi_bar_0_2_0_12_3_ + omega_0_2_0_12_) + (-5)*beta_0_2_0_12_ =l= 0 ;
c17_19_161__hi.. beta_0_2_0_14_ - (5 - (phi_bar_0_2_0_14_0_ + phi_bar_0_2_0_14_1_ + phi_bar_0_2_0_14_2_ + phi_bar_0_2_0_14_3_ + omega_0_2_0_14_)) =l= 0 ;
c17_19_162__hi.. 5 - (phi_bar_0_2_0_14_0_ + phi_bar_0_2_0_14_1_ + phi_bar_0_2_0_14_2_ + phi_bar_0_2_0_14_3_ + omega_0_2_0_14_) + (-5)*beta_0_2_0_14_ =l= 0 ;
c17_19_163__hi.. beta_0_2_0_16_ - (5 - (phi_bar_0_2_0_16_0_ + phi_bar_0_2_0_16_1_ + phi_bar_0_2_0_16_2_ + phi_bar_0_2_0_16_3_ + omega_0_2_0_16_)) =l= 0 ;
c17_19_164__hi.. 5 - (phi_bar_0_2_0_16_0_ + phi_bar_0_2_0_16_1_ + phi_bar_0_2_0_16_2_ + phi_bar_0_2_0_16_3_ + omega_0_2_0_16_) + (-5)*beta_0_2_0_16_ =l= 0 ;
c17_19_165__hi.. beta_0_2_0_17_ - (5 - (phi_bar_0_2_0_17_0_ + phi_bar_0_2_0_17_1_ + phi_bar_0_2_0_17_2_ + phi_bar_0_2_0_17_3_ + omega_0_2_0_17_)) =l= 0 ;
c17_19_166__hi.. 5 - (phi_bar_0_2_0_17_0_ + phi_bar_0_2_0_17_1_ + phi_bar_0_2_0_17_2_ + phi_bar_0_2_0_17_3_ + omega_0_2_0_17_) + (-5)*beta_0_2_0_17_ =l= 0 ;
c17_19_167__hi.. beta_0_2_0_19_ - (5 - (phi_bar_0_2_0_19_0_ + phi_bar_0_2_0_19_1_ + phi_bar_0_2_0_19_2_ + phi_bar_0_2_0_19_3_ + omega_0_2_0_19_)) =l= 0 ;
c17_19_168__hi.. 5 - (phi_bar_0_2_0_19_0_ + phi_bar_0_2_0_19_1_ + phi_bar_0_2_0_19_2_ + phi_bar_0_2_0_19_3_ + omega_0_2_0_19_) + (-5)*beta_0_2_0_19_ =l= 0 ;
c17_19_169__hi.. beta_0_2_0_22_ - (5 - (phi_bar_0_2_0_22_0_ + phi_bar_0_2_0_22_1_ + phi_bar_0_2_0_22_2_ + phi_bar_0_2_0_22_3_ + omega_0_2_0_22_)) =l= 0 ;
c17_19_170__hi.. 5 - (phi_bar_0_2_0_22_0_ + phi_bar_0_2_0_22_1_ + phi_bar_0_2_0_22_2_ + phi_bar_0_2_0_22_3_ + omega_0_2_0_22_) + (-5)*beta_0_2_0_22_ =l= 0 ;
c17_19_171__hi.. beta_0_2_0_23_ - (5 - (phi_bar_0_2_0_23_0_ + phi_bar_0_2_0_23_1_ + phi_bar_0_2_0_23_2_ + phi_bar_0_2_0_23_3_ + omega_0_2_0_23_)) =l= 0 ;
c17_19_172__hi.. 5 - (phi_bar_0_2_0_23_0_ + phi_bar_0_2_0_23_1_ + phi_bar_0_2_0_23_2_ + phi_bar_0_2_0_23_3_ + omega_0_2_0_23_) + (-5)*beta_0_2_0_23_ =l= 0 ;
c17_19_173__hi.. beta_0_2_0_24_ - (5 - (phi_bar_0_2_0_24_0_ + phi_bar_0_2_0_24_1_ + phi_bar_0_2_0_24_2_ + phi_bar_0_2_0_24_3_ + omega_0_2_0_24_)) =l= 0 ;
c17_19_174__hi.. 5 - (phi_bar_0_2_0_24_0_ + phi_bar_0_2_0_24_1_ + phi_bar_0_2_0_24_2_ + phi_bar_0_2_0_24_3_ + omega_0_2_0_24_) + (-5)*beta_0_2_0_24_ =l= 0 ;
c17_19_175__hi.. beta_0_2_0_26_ - (5 - (phi_bar_0_2_0_26_0_ + phi_bar_0_2_0_26_1_ + phi_bar_0_2_0_26_2_ + phi_bar_0_2_0_26_3_ + omega_0_2_0_26_)) =l= 0 ;
c17_19_176__hi.. 5 - (phi_bar_0_2_0_26_0_ + phi_bar_0_2_0_26_1_ + phi_bar_0_2_0_26_2_ + phi_bar_0_2_0_26_3_ + omega_0_2_0_26_) + (-5)*beta_0_2_0_26_ =l= 0 ;
c17_19_177__hi.. beta_0_2_0_27_ - (5 - (phi_bar_0_2_0_27_0_ + phi_bar_0_2_0_27_1_ + phi_bar_0_2_0_27_2_ + phi_bar_0_2_0_27_3_ + omega_0_2_0_27_)) =l= 0 ;
c17_19_178__hi.. 5 - (phi_bar_0_2_0_27_0_ + phi_bar_0_2_0_27_1_ + phi_bar_0_2_0_27_2_ + phi_bar_0_2_0_27_3_ + omega_0_2_0_27_) + (-5)*beta_0_2_0_27_ =l= 0 ;
c17_19_179__hi.. beta_0_2_0_29_ - (5 - (phi_bar_0_2_0_29_0_ + phi_bar_0_2_0_29_1_ + phi_bar_0_2_0_29_2_ + phi_bar_0_2_0_29_3_ + omega_0_2_0_29_)) =l= 0 ;
c17_19_180__hi.. 5 - (phi_bar_0_2_0_29_0_ + phi_bar_0_2_0_29_1_ + phi_bar_0_2_0_29_2_ + phi_bar_0_2_0_29_3_ + omega_0_2_0_29_) + (-5)*beta_0_2_0_29_ =l= 0 ;
c17_19_181__hi.. beta_0_2_0_31_ - (5 - (phi_bar_0_2_0_31_0_ + phi_bar_0_2_0_31_1_ + phi_bar_0_2_0_31_2_ + phi_bar_0_2_0_31_3_ + omega_0_2_0_31_)) =l= 0 ;
c17_19_182__hi.. 5 - (phi_bar_0_2_0_31_0_ + phi_bar_0_2_0_31_1_ + phi_bar_0_2_0_31_2_ + phi_bar_0_2_0_31_3_ + omega_0_2_0_31_) + (-5)*beta_0_2_0_31_ =l= 0 ;
c17_19_183__hi.. beta_0_2_0_32_ - (5 - (phi_bar_0_2_0_32_0_ + phi_bar_0_2_0_32_1_ + phi_bar_0_2_0_32_2_ + phi_bar_0_2_0_32_3_ + omega_0_2_0_32_)) =l= 0 ;
c17_19_184__hi.. 5 - (phi_bar_0_2_0_32_0_ + phi_bar_0_2_0_32_1_ + phi_bar_0_2_0_32_2_ + phi_bar_0_2_0_32_3_ + omega_0_2_0_32_) + (-5)*beta_0_2_0_32_ =l= 0 ;
c17_19_185__hi.. beta_0_2_0_34_ - (5 - (phi_bar_0_2_0_34_0_ + phi_bar_0_2_0_34_1_ + phi_bar_0_2_0_34_2_ + phi_bar_0_2_0_34_3_ + omega_0_2_0_34_)) =l= 0 ;
c17_19_186__hi.. 5 - (phi_bar_0_2_0_34_0_ + phi_bar_0_2_0_34_1_ + phi_bar_0_2_0_34_2_ + phi_bar_0_2_0_34_3_ + omega_0_2_0_34_) + (-5)*beta_0_2_0_34_ =l= 0 ;
c17_19_187__hi.. beta_0_2_0_36_ - (5 - (phi_bar_0_2_0_36_0_ + phi_bar_0_2_0_36_1_ + phi_bar_0_2_0_36_2_ + phi_bar_0_2_0_36_3_ + omega_0_2_0_36_)) =l= 0 ;
c17_19_188__hi.. 5 - (phi_bar_0_2_0_36_0_ + phi_bar_0_2_0_36_1_ + phi_bar_0_2_0_36_2_ + phi_bar_0_2_0_36_3_ + omega_0_2_0_36_) + (-5)*beta_0_2_0_36_ =l= 0 ;
c17_19_189__hi.. beta_0_2_0_37_ - (5 - (phi_bar_0_2_0_37_0_ + phi_bar_0_2_0_37_1_ + phi_bar_0_2_0_37_2_ + phi_bar_0_2_0_37_3_ + omega_0_2_0_37_)) =l= 0 ;
c17_19_190__hi.. 5 - (phi_bar_0_2_0_37_0_ + phi_bar_0_2_0_37_1_ + phi_bar_0_2_0_37_2_ + phi_bar_0_2_0_37_3_ + omega_0_2_0_37_) + (-5)*beta_0_2_0_37_ =l= 0 ;
c17_19_191__hi.. beta_0_2_0_39_ - (5 - (phi_bar_0_2_0_39_0_ + phi_bar_0_2_0_39_1_ + phi_bar_0_2_0_39_2_ + phi_bar_0_2_0_39_3_ + omega_0_2_0_39_)) =l= 0 ;
c17_19_192__hi.. 5 - (phi_bar_0_2_0_39_0_ + phi_bar_0_2_0_39_1_ + phi_bar_0_2_0_39_2_ + phi_bar_0_2_0_39_3_ + omega_0_2_0_39_) + (-5)*beta_0_2_0_39_ =l= 0 ;
c17_19_193__hi.. beta_0_2_1_2_ - (5 - (phi_bar_0_2_1_2_0_ + phi_bar_0_2_1_2_1_ + phi_bar_0_2_1_2_2_ + phi_bar_0_2_1_2_3_ + omega_0_2_1_2_)) =l= 0 ;
c17_19_194__hi.. 5 - (phi_bar_0_2_1_2_0_ + phi_bar_0_2_1_2_1_ + phi_bar_0_2_1_2_2_ + phi_bar_0_2_1_2_3_ + omega_0_2_1_2_) + (-5)*beta_0_2_1_2_ =l= 0 ;
c17_19_195__hi.. beta_0_2_1_3_ - (5 - (phi_bar_0_2_1_3_0_ + phi_bar_0_2_1_3_1_ + phi_bar_0_2_1_3_2_ + phi_bar_0_2_1_3_3_ + omega_0_2_1_3_)) =l= 0 ;
c17_19_196__hi.. 5 - (phi_bar_0_2_1_3_0_ + phi_bar_0_2_1_3_1_ + phi_bar_0_2_1_3_2_ + phi_bar_0_2_1_3_3_ + omega_0_2_1_3_) + (-5)*beta_0_2_1_3_ =l= 0 ;
c17_19_197__hi.. beta_0_2_1_4_ - (5 - (phi_bar_0_2_1_4_0_ + phi_bar_0_2_1_4_1_ + phi_bar_0_2_1_4_2_ + phi_bar_0_2_1_4_3_ + omega_0_2_1_4_)) =l= 0 ;
c17_19_198__hi.. 5 - (phi_bar_0_2_1_4_0_ + phi_bar_0_2_1_4_1_ + phi_bar_0_2_1_4_2_ + phi_bar_0_2_1_4_3_ + omega_0_2_1_4_) + (-5)*beta_0_2_1_4_ =l= 0 ;
c17_19_199__hi.. beta_0_2_1_7_ - (5 - (phi_bar_0_2_1_7_0_ + phi_bar_0_2_1_7_1_ + phi_bar_0_2_1_7_2_ + phi_bar_0_2_1_7_3_ + omega_0_2_1_7_)) =l= 0 ;
c17_19_200__hi.. 5 - (phi_bar_0_2_1_7_0_ + phi_bar_0_2_1_7_1_ + phi_bar_0_2_1_7_2_ + phi_bar_0_2_1_7_3_ + omega_0_2_1_7_) + (-5)*beta_0_2_1_7_ =l= 0 ;
c17_19_201__hi.. beta_0_2_1_8_ - (5 - (phi_bar_0_2_1_8_0_ + phi_bar_0_2_1_8_1_ + phi_bar_0_2_1_8_2_ + phi_bar_0_2_1_8_3_ + omega_0_2_1_8_)) =l= 0 ;
c17_19_202__hi.. 5 - (phi_bar_0_2_1_8_0_ + phi_bar_0_2_1_8_1_ + phi_bar_0_2_1_8_2_ + phi_bar_0_2_1_8_3_ + omega_0_2_1_8_) + (-5)*beta_0_2_1_8_ =l= 0 ;
c17_19_203__hi.. beta_0_2_1_9_ - (5 - (phi_bar_0_2_1_9_0_ + phi_bar_0_2_1_9_1_ + phi_bar_0_2_1_9_2_ + phi_bar_0_2_1_9_3_ + omega_0_2_1_9_)) =l= 0 ;
c17_19_204__hi.. 5 - (phi_bar_0_2_1_9_0_ + phi_bar_0_2_1_9_1_ + phi_bar_0_2_1_9_2_ + phi_bar_0_2_1_9_3_ + omega_0_2_1_9_) + (-5)*beta_0_2_1_9_ =l= 0 ;
c17_19_205__hi.. beta_0_2_1_12_ - (5 - (phi_bar_0_2_1_12_0_ + phi_bar_0_2_1_12_1_ + phi_bar_0_2_1_12_2_ + phi_bar_0_2_1_12_3_ + omega_0_2_1_12_)) =l= 0 ;
c17_19_206__hi.. 5 - (phi_bar_0_2_1_12_0_ + phi_bar_0_2_1_12_1_ + phi_bar_0_2_1_12_2_ + phi_bar_0_2_1_12_3_ + omega_0_2_1_12_) + (-5)*beta_0_2_1_12_ =l= 0 ;
c17_19_207__hi.. beta_0_2_1_13_ - (5 - (phi_bar_0_2_1_13_0_ + phi_bar_0_2_1_13_1_ + phi_bar_0_2_1_13_2_ + phi_bar_0_2_1_13_3_ + omega_0_2_1_13_)) =l= 0 ;
c17_19_208__hi.. 5 - (phi_bar_0_2_1_13_0_ + phi_bar_0_2_1_13_1_ + phi_bar_0_2_1_13_2_ + phi_bar_0_2_1_13_3_ + omega_0_2_1_13_) + (-5)*beta_0_2_1_13_ =l= 0 ;
c17_19_209__hi.. beta_0_2_1_14_ - (5 - (phi_bar_0_2_1_14_0_ + phi_bar_0_2_1_14_1_ + phi_bar_0_2_1_14_2_ + phi_bar_0_2_1_14_3_ + omega_0_2_1_14_)) =l= 0 ;
c17_19_210__hi.. 5 - (phi_bar_0_2_1_14_0_ + phi_bar_0_2_1_14_1_ + phi_bar_0_2_1_14_2_ + phi_bar_0_2_1_14_3_ + omega_0_2_1_14_) + (-5)*beta_0_2_1_14_ =l= 0 ;
c17_19_211__hi.. beta_0_2_1_17_ - (5 - (phi_bar_0_2_1_17_0_ + phi_bar_0_2_1_17_1_ + phi_bar_0_2_1_17_2_ + phi_bar_0_2_1_17_3_ + omega_0_2_1_17_)) =l= 0 ;
c17_19_212__hi.. 5 - (phi_bar_0_2_1_17_0_ + phi_bar_0_2_1_17_1_ + phi_bar_0_2_1_17_2_ + phi_bar_0_2_1_17_3_ + omega_0_2_1_17_) + (-5)*beta_0_2_1_17_ =l= 0 ;
c17_19_213__hi.. beta_0_2_1_18_ - (5 - (phi_bar_0_2_1_18_0_ + phi_bar_0_2_1_18_1_ + phi_bar_0_2_1_18_2_ + phi_bar_0_2_1_18_3_ + omega_0_2_1_18_)) =l= 0 ;
c17_19_214__hi.. 5 - (phi_bar_0_2_1_18_0_ + phi_bar_0_2_1_18_1_ + phi_bar_0_2_1_18_2_ + phi_bar_0_2_1_18_3_ + omega_0_2_1_18_) + (-5)*beta_0_2_1_18_ =l= 0 ;
c17_19_215__hi.. beta_0_2_1_19_ - (5 - (phi_bar_0_2_1_19_0_ + phi_bar_0_2_1_19_1_ + phi_bar_0_2_1_19_2_ + phi_bar_0_2_1_19_3_ + omega_0_2_1_19_)) =l= 0 ;
c17_19_216__hi.. 5 - (phi_bar_0_2_1_19_0_ + phi_bar_0_2_1_19_1_ + phi_bar_0_2_1_19_2_ + phi_bar_0_2_1_19_3_ + omega_0_2_1_19_) + (-5)*beta_0_2_1_19_ =l= 0 ;
c17_19_217__hi.. beta_0_2_1_22_ - (5 - (phi_bar_0_2_1_22_0_ + phi_bar_0_2_1_22_1_ + phi_bar_0_2_1_22_2_ + phi_bar_0_2_1_22_3_ + omega_0_2_1_22_)) =l= 0 ;
c17_19_218__hi.. 5 - (phi_bar_0_2_1_22_0_ + phi_bar_0_2_1_22_1_ + phi_bar_0_2_1_22_2_ + phi_bar_0_2_1_22_3_ + omega_0_2_1_22_) + (-5)*beta_0_2_1_22_ =l= 0 ;
c17_19_219__hi.. beta_0_2_1_23_ - (5 - (phi_bar_0_2_1_23_0_ + phi_bar_0_2_1_23_1_ + phi_bar_0_2_1_23_2_ + phi_bar_0_2_1_23_3_ + omega_0_2_1_23_)) =l= 0 ;
c17_19_220__hi.. 5 - (phi_bar_0_2_1_23_0_ + phi_bar_0_2_1_23_1_ + phi_bar_0_2_1_23_2_ + phi_bar_0_2_1_23_3_ + omega_0_2_1_23_) + (-5)*beta_0_2_1_23_ =l= 0 ;
c17_19_221__hi.. beta_0_2_1_24_ - (5 - (phi_bar_0_2_1_24_0_ + phi_bar_0_2_1_24_1_ + phi_bar_0_2_1_24_2_ + phi_bar_0_2_1_24_3_ + omega_0_2_1_24_)) =l= 0 ;
c17_19_222__hi.. 5 - (phi_bar_0_2_1_24_0_ + phi_bar_0_2_1_24_1_ + phi_bar_0_2_1_24_2_ + phi_bar_0_2_1_24_3_ + omega_0_2_1_24_) + (-5)*beta_0_2_1_24_ =l= 0 ;
c17_19_223__hi.. beta_0_2_1_27_ - (5 - (phi_bar_0_2_1_27_0_ + phi_bar_0_2_1_27_1_ + phi_bar_0_2_1_27_2_ + phi_bar_0_2_1_27_3_ + omega_0_2_1_27_)) =l= 0 ;
c17_19_224__hi.. 5 - (phi_bar_0_2_1_27_0_ + phi_bar_0_2_1_27_1_ + phi_bar_0_2_1_27_2_ + phi_bar_0_2_1_27_3_ + omega_0_2_1_27_) + (-5)*beta_0_2_1_27_ =l= 0 ;
c17_19_225__hi.. beta_0_2_1_28_ - (5 - (phi_bar_0_2_1_28_0_ + phi_bar_0_2_1_28_1_ + phi_bar_0_2_1_28_2_ + phi_bar_0_2_1_28_3_ + omega_0_2_1_28_)) =l= 0 ;
c17_19_226__hi.. 5 - (phi_bar_0_2_1_28_0_ + phi_bar_0_2_1_28_1_ + phi_bar_0_2_1_28_2_ + phi_bar_0_2_1_28_3_ + omega_0_2_1_28_) + (-5)*beta_0_2_1_28_ =l= 0 ;
c17_19_227__hi.. beta_0_2_1_29_ - (5 - (phi_bar_0_2_1_29_0_ + phi_bar_0_2_1_29_1_ + phi_bar_0_2_1_29_2_ + phi_bar_0_2_1_29_3_ + omega_0_2_1_29_)) =l= 0 ;
c17_19_228__hi.. 5 - (phi_bar_0_2_1_29_0_ + phi_bar_0_2_1_29_1_ + phi_bar_0_2_1_29_2_ + phi_bar_0_2_1_29_3_ + omega_0_2_1_29_) + (-5)*beta_0_2_1_29_ =l= 0 ;
c17_19_229__hi.. beta_0_2_1_32_ - (5 - (phi_bar_0_2_1_32_0_ + phi_bar_0_2_1_32_1_ + phi_bar_0_2_1_32_2_ + phi_bar_0_2_1_32_3_ + omega_0_2_1_32_)) =l= 0 ;
c17_19_230__hi.. 5 - (phi_bar_0_2_1_32_0_ + phi_bar_0_2_1_32_1_ + phi_bar_0_2_1_32_2_ + phi_bar_0_2_1_32_3_ + omega_0_2_1_32_) + (-5)*beta_0_2_1_32_ =l= 0 ;
c17_19_231__hi.. beta_0_2_1_33_ - (5 - (phi_bar_0_2_1_33_0_ + phi_bar_0_2_1_33_1_ + phi_bar_0_2_1_33_2_ + phi_bar_0_2_1_33_3_ + omega_0_2_1_33_)) =l= 0 ;
c17_19_232__hi.. 5 - (phi_bar_0_2_1_33_0_ + phi_bar_0_2_1_33_1_ + phi_bar_0_2_1_33_2_ + phi_bar_0_2_1_33_3_ + omega_0_2_1_33_) + (-5)*beta_0_2_1_33_ =l= 0 ;
c17_19_233__hi.. beta_0_2_1_34_ - (5 - (phi_bar_0_2_1_34_0_ + phi_bar_0_2_1_34_1_ + phi_bar_0_2_1_34_2_ + phi_bar_0_2_1_34_3_ + omega_0_2_1_34_)) =l= 0 ;
c17_19_234__hi.. 5 - (phi_bar_0_2_1_34_0_ + phi_bar_0_2_1_34_1_ + phi_bar_0_2_1_34_2_ + phi_bar_0_2_1_34_3_ + omega_0_2_1_34_) + (-5)*beta_0_2_1_34_ =l= 0 ;
c17_19_235__hi.. beta_0_2_1_37_ - (5 - (phi_bar_0_2_1_37_0_ + phi_bar_0_2_1_37_1_ + phi_bar_0_2_1_37_2_ + phi_bar_0_2_1_37_3_ + omega_0_2_1_37_)) =l= 0 ;
c17_19_236__hi.. 5 - (phi_bar_0_2_1_37_0_ + phi_bar_0_2_1_37_1_ + phi_bar_0_2_1_37_2_ + phi_bar_0_2_1_37_3_ + omega_0_2_1_37_) + (-5)*beta_0_2_1_37_ =l= 0 ;
c17_19_237__hi.. beta_0_2_1_38_ - (5 - (phi_bar_0_2_1_38_0_ + phi_bar_0_2_1_38_1_ + phi_bar_0_2_1_38_2_ + phi_bar_0_2_1_38_3_ + omega_0_2_1_38_)) =l= 0 ;
c17_19_238__hi.. 5 - (phi_bar_0_2_1_38_0_ + phi_bar_0_2_1_38_1_ + phi_bar_0_2_1_38_2_ + phi_bar_0_2_1_38_3_ + omega_0_2_1_38_) + (-5)*beta_0_2_1_38_ =l= 0 ;
c17_19_239__hi.. beta_0_2_1_39_ - (5 - (phi_bar_0_2_1_39_0_ + phi_bar_0_2_1_39_1_ + phi_bar_0_2_1_39_2_ + phi_bar_0_2_1_39_3_ + omega_0_2_1_39_)) =l= 0 ;
c17_19_240__hi.. 5 - (phi_bar_0_2_1_39_0_ + phi_bar_0_2_1_39_1_ + phi_bar_0_2_1_39_2_ + phi_bar_0_2_1_39_3_ + omega_0_2_1_39_) + (-5)*beta_0_2_1_39_ =l= 0 ;
c17_19_241__hi.. beta_0_2_2_2_ - (5 - (phi_bar_0_2_2_2_0_ + phi_bar_0_2_2_2_1_ + phi_bar_0_2_2_2_2_ + phi_bar_0_2_2_2_3_ + omega_0_2_2_2_)) =l= 0 ;
c17_19_242__hi.. 5 - (phi_bar_0_2_2_2_0_ + phi_bar_0_2_2_2_1_ + phi_bar_0_2_2_2_2_ + phi_bar_0_2_2_2_3_ + omega_0_2_2_2_) + (-5)*beta_0_2_2_2_ =l= 0 ;
c17_19_243__hi.. beta_0_2_2_3_ - (5 - (phi_bar_0_2_2_3_0_ + phi_bar_0_2_2_3_1_ + phi_bar_0_2_2_3_2_ + phi_bar_0_2_2_3_3_ + omega_0_2_2_3_)) =l= 0 ;
c17_19_244__hi.. 5 - (phi_bar_0_2_2_3_0_ + phi_bar_0_2_2_3_1_ + phi_bar_0_2_2_3_2_ + phi_bar_0_2_2_3_3_ + omega_0_2_2_3_) + (-5)*beta_0_2_2_3_ =l= 0 ;
c17_19_245__hi.. beta_0_2_2_4_ - (5 - (phi_bar_0_2_2_4_0_ + phi_bar_0_2_2_4_1_ + phi_bar_0_2_2_4_2_ + phi_bar_0_2_2_4_3_ + omega_0_2_2_4_)) =l= 0 ;
c17_19_246__hi.. 5 - (phi_bar_0_2_2_4_0_ + phi_bar_0_2_2_4_1_ + phi_bar_0_2_2_4_2_ + phi_bar_0_2_2_4_3_ + omega_0_2_2_4_) + (-5)*beta_0_2_2_4_ =l= 0 ;
c17_19_247__hi.. beta_0_2_2_7_ - (5 - (phi_bar_0_2_2_7_0_ + phi_bar_0_2_2_7_1_ + phi_bar_0_2_2_7_2_ + phi_bar_0_2_2_7_3_ + omega_0_2_2_7_)) =l= 0 ;
c17_19_248__hi.. 5 - (phi_bar_0_2_2_7_0_ + phi_bar_0_2_2_7_1_ + phi_bar_0_2_2_7_2_ + phi_bar_0_2_2_7_3_ + omega_0_2_2_7_) + (-5)*beta_0_2_2_7_ =l= 0 ;
c17_19_249__hi.. beta_0_2_2_8_ - (5 - (phi_bar_0_2_2_8_0_ + phi_bar_0_2_2_8_1_ + phi_bar_0_2_2_8_2_ + phi_bar_0_2_2_8_3_ + omega_0_2_2_8_)) =l= 0 ;
c17_19_250__hi.. 5 - (phi_bar_0_2_2_8_0_ + phi_bar_0_2_2_8_1_ + phi_bar_0_2_2_8_2_ + phi_bar_0_2_2_8_3_ + omega_0_2_2_8_) + (-5)*beta_0_2_2_8_ =l= 0 ;
c17_19_251__hi.. beta_0_2_2_9_ - (5 - (phi_bar_0_2_2_9_0_ + phi_bar_0_2_2_9_1_ + phi_bar_0_2_2_9_2_ + phi_bar_0_2_2_9_3_ + omega_0_2_2_9_)) =l= 0 ;
c17_19_252__hi.. 5 - (phi_bar_0_2_2_9_0_ + phi_bar_0_2_2_9_1_ + phi_bar_0_2_2_9_2_ + phi_bar_0_2_2_9_3_ + omega_0_2_2_9_) + (-5)*beta_0_2_2_9_ =l= 0 ;
c17_19_253__hi.. beta_0_2_2_12_ - (5 - (phi_bar_0_2_2_12_0_ + phi_bar_0_2_2_12_1_ + phi_bar_0_2_2_12_2_ + phi_bar_0_2_2_12_3_ + omega_0_2_2_12_)) =l= 0 ;
c17_19_254__hi.. 5 - (phi_bar_0_2_2_12_0_ + phi_bar_0_2_2_12_1_ + phi_bar_0_2_2_12_2_ + phi_bar_0_2_2_12_3_ + omega_0_2_2_12_) + (-5)*beta_0_2_2_12_ =l= 0 ;
c17_19_255__hi.. beta_0_2_2_13_ - (5 - (phi_bar_0_2_2_13_0_ + phi_bar_0_2_2_13_1_ + phi_bar_0_2_2_13_2_ + phi_bar_0_2_2_13_3_ + omega_0_2_2_13_)) =l= 0 ;
c17_19_256__hi.. 5 - (phi_bar_0_2_2_13_0_ + phi_bar_0_2_2_13_1_ + phi_bar_0_2_2_13_2_ + phi_bar_0_2_2_13_3_ + omega_0_2_2_13_) + (-5)*beta_0_2_2_13_ =l= 0 ;
c17_19_257__hi.. beta_0_2_2_14_ - (5 - (phi_bar_0_2_2_14_0_ + phi_bar_0_2_2_14_1_ + phi_bar_0_2_2_14_2_ + phi_bar_0_2_2_14_3_ + omega_0_2_2_14_)) =l= 0 ;
c17_19_258__hi.. 5 - (phi_bar_0_2_2_14_0_ + phi_bar_0_2_2_14_1_ + phi_bar_0_2_2_14_2_ + phi_bar_0_2_2_14_3_ + omega_0_2_2_14_) + (-5)*beta_0_2_2_14_ =l= 0 ;
c17_19_259__hi.. beta_0_2_2_17_ - (5 - (phi_bar_0_2_2_17_0_ + phi_bar_0_2_2_17_1_ + phi_bar_0_2_2_17_2_ + phi_bar_0_2_2_17_3_ + omega_0_2_2_17_)) =l= 0 ;
c17_19_260__hi.. 5 - (phi_bar_0_2_2_17_0_ + phi_bar_0_2_2_17_1_ + phi_bar_0_2_2_17_2_ + phi_bar_0_2_2_17_3_ + omega_0_2_2_17_) + (-5)*beta_0_2_2_17_ =l= 0 ;
c17_19_261__hi.. beta_0_2_2_18_ - (5 - (phi_bar_0_2_2_18_0_ + phi_bar_0_2_2_18_1_ + phi_bar_0_2_2_18_2_ + phi_bar_0_2_2_18_3_ + omega_0_2_2_18_)) =l= 0 ;
c17_19_262__hi.. 5 - (phi_bar_0_2_2_18_0_ + phi_bar_0_2_2_18_1_ + phi_bar_0_2_2_18_2_ + phi_bar_0_2_2_18_3_ + omega_0_2_2_18_) + (-5)*beta_0_2_2_18_ =l= 0 ;
c17_19_263__hi.. beta_0_2_2_19_ - (5 - (phi_bar_0_2_2_19_0_ + phi_bar_0_2_2_19_1_ + phi_bar_0_2_2_19_2_ + phi_bar_0_2_2_19_3_ + omega_0_2_2_19_)) =l= 0 ;
c17_19_264__hi.. 5 - (phi_bar_0_2_2_19_0_ + phi_bar_0_2_2_19_1_ + phi_bar_0_2_2_19_2_ + phi_bar_0_2_2_19_3_ + omega_0_2_2_19_) + (-5)*beta_0_2_2_19_ =l= 0 ;
c17_19_265__hi.. beta_0_2_2_22_ - (5 - (phi_bar_0_2_2_22_0_ + phi_bar_0_2_2_22_1_ + phi_bar_0_2_2_22_2_ + phi_bar_0_2_2_22_3_ + omega_0_2_2_22_)) =l= 0 ;
c17_19_266__hi.. 5 - (phi_bar_0_2_2_22_0_ + phi_bar_0_2_2_22_1_ + phi_bar_0_2_2_22_2_ + phi_bar_0_2_2_22_3_ + omega_0_2_2_22_) + (-5)*beta_0_2_2_22_ =l= 0 ;
c17_19_267__hi.. beta_0_2_2_23_ - (5 - (phi_bar_0_2_2_23_0_ + phi_bar_0_2_2_23_1_ + phi_bar_0_2_2_23_2_ + phi_bar_0_2_2_23_3_ + omega_0_2_2_23_)) =l= 0 ;
c17_19_268__hi.. 5 - (phi_bar_0_2_2_23_0_ + phi_bar_0_2_2_23_1_ + phi_bar_0_2_2_23_2_ + phi_bar_0_2_2_23_3_ + omega_0_2_2_23_) + (-5)*beta_0_2_2_23_ =l= 0 ;
c17_19_269__hi.. beta_0_2_2_24_ - (5 - (phi_bar_0_2_2_24_0_ + phi_bar_0_2_2_24_1_ + phi_bar_0_2_2_24_2_ + phi_bar_0_2_2_24_3_ + omega_0_2_2_24_)) =l= 0 ;
c17_19_270__hi.. 5 - (phi_bar_0_2_2_24_0_ + phi_bar_0_2_2_24_1_ + phi_bar_0_2_2_24_2_ + phi_bar_0_2_2_24_3_ + omega_0_2_2_24_) + (-5)*beta_0_2_2_24_ =l= 0 ;
c17_19_271__hi.. beta_0_2_2_27_ - (5 - (phi_bar_0_2_2_27_0_ + phi_bar_0_2_2_27_1_ + phi_bar_0_2_2_27_2_ + phi_bar_0_2_2_27_3_ + omega_0_2_2_27_)) =l= 0 ;
c17_19_272__hi.. 5 - (phi_bar_0_2_2_27_0_ + phi_bar_0_2_2_27_1_ + phi_bar_0_2_2_27_2_ + phi_bar_0_2_2_27_3_ + omega_0_2_2_27_) + (-5)*beta_0_2_2_27_ =l= 0 ;
c17_19_273__hi.. beta_0_2_2_28_ - (5 - (phi_bar_0_2_2_28_0_ + phi_bar_0_2_2_28_1_ + phi_bar_0_2_2_28_2_ + phi_bar_0_2_2_28_3_ + omega_0_2_2_28_)) =l= 0 ;
c17_19_274__hi.. 5 - (phi_bar_0_2_2_28_0_ + phi_bar_0_2_2_28_1_ + phi_bar_0_2_2_28_2_ + phi_bar_0_2_2_28_3_ + omega_0_2_2_28_) + (-5)*beta_0_2_2_28_ =l= 0 ;
c17_19_275__hi.. beta_0_2_2_29_ - (5 - (phi_bar_0_2_2_29_0_ + phi_bar_0_2_2_29_1_ + phi_bar_0_2_2_29_2_ + phi_bar_0_2_2_29_3_ + omega_0_2_2_29_)) =l= 0 ;
c17_19_276__hi.. 5 - (phi_bar_0_2_2_29_0_ + phi_bar_0_2_2_29_1_ + phi_bar_0_2_2_29_2_ + phi_bar_0_2_2_29_3_ + omega_0_2_2_29_) + (-5)*beta_0_2_2_29_ =l= 0 ;
c17_19_277__hi.. beta_0_2_2_32_ - (5 - (phi_bar_0_2_2_32_0_ + phi_bar_0_2_2_32_1_ + phi_bar_0_2_2_32_2_ + phi_bar_0_2_2_32_3_ + omega_0_2_2_32_)) =l= 0 ;
c17_19_278__hi.. 5 - (phi_bar_0_2_2_32_0_ + phi_bar_0_2_2_32_1_ + phi_bar_0_2_2_32_2_ + phi_bar_0_2_2_32_3_ + omega_0_2_2_32_) + (-5)*beta_0_2_2_32_ =l= 0 ;
c17_19_279__hi.. beta_0_2_2_33_ - (5 - (phi_bar_0_2_2_33_0_ + phi_bar_0_2_2_33_1_ + phi_bar_0_2_2_33_2_ + phi_bar_0_2_2_33_3_ + omega_0_2_2_33_)) =l= 0 ;
c17_19_280__hi.. 5 - (phi_bar_0_2_2_33_0_ + phi_bar_0_2_2_33_1_ + phi_bar_0_2_2_33_2_ + phi_bar_0_2_2_33_3_ + omega_0_2_2_33_) + (-5)*beta_0_2_2_33_ =l= 0 ;
c17_19_281__hi.. beta_0_2_2_34_ - (5 - (phi_bar_0_2_2_34_0_ + phi_bar_0_2_2_34_1_ + phi_bar_0_2_2_34_2_ + phi_bar_0_2_2_34_3_ + omega_0_2_2_34_)) =l= 0 ;
c17_19_282__hi.. 5 - (phi_bar_0_2_2_34_0_ + phi_bar_0_2_2_34_1_ + phi_bar_0_2_2_34_2_ + phi_bar_0_2_2_34_3_ + omega_0_2_2_34_) + (-5)*beta_0_2_2_34_ =l= 0 ;
c17_19_283__hi.. beta_0_2_2_37_ - (5 - (phi_bar_0_2_2_37_0_ + phi_bar_0_2_2_37_1_ + phi_bar_0_2_2_37_2_ + phi_bar_0_2_2_37_3_ + omega_0_2_2_37_)) =l= 0 ;
c17_19_284__hi.. 5 - (phi_bar_0_2_2_37_0_ + phi_bar_0_2_2_37_1_ + phi_bar_0_2_2_37_2_ + phi_bar_0_2_2_37_3_ + omega_0_2_2_37_) + (-5)*beta_0_2_2_37_ =l= 0 ;
c17_19_285__hi.. beta_0_2_2_38_ - (5 - (phi_bar_0_2_2_38_0_ + phi_bar_0_2_2_38_1_ + phi_bar_0_2_2_38_2_ + phi_bar_0_2_2_38_3_ + omega_0_2_2_38_)) =l= 0 ;
c17_19_286__hi.. 5 - (phi_bar_0_2_2_38_0_ + phi_bar_0_2_2_38_1_ + phi_bar_0_2_2_38_2_ + phi_bar_0_2_2_38_3_ + omega_0_2_2_38_) + (-5)*beta_0_2_2_38_ =l= 0 ;
c17_19_287__hi.. beta_0_2_2_39_ - (5 - (phi_bar_0_2_2_39_0_ + phi_bar_0_2_2_39_1_ + phi_bar_0_2_2_39_2_ + phi_bar_0_2_2_39_3_ + omega_0_2_2_39_)) =l= 0 ;
c17_19_288__hi.. 5 - (phi_bar_0_2_2_39_0_ + phi_bar_0_2_2_39_1_ + phi_bar_0_2_2_39_2_ + phi_bar_0_2_2_39_3_ + omega_0_2_2_39_) + (-5)*beta_0_2_2_39_ =l= 0 ;
c21_22_1__hi.. psi_bar_0_1_0_0_ + (-1) =l= 0 ;
c21_22_2__hi.. psi_bar_0_1_0_0_ + (-1) =l= 0 ;
c21_22_3__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_2_ =l= 0 ;
c21_22_4__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_3_ =l= 0 ;
c21_22_5__hi.. psi_bar_0_1_0_0_ - beta_0_1_0_4_ =l= 0 ;
c21_22_6__hi.. 1 - psi_bar_0_1_0_0_ - (5 - (1 + 1 + beta_0_1_0_2_ + beta_0_1_0_3_ + beta_0_1_0_4_)) =l= 0 ;
c21_22_7__hi.. psi_bar_0_1_0_1_ + (-1) =l= 0 ;
c21_22_8__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_6_ =l= 0 ;
c21_22_9__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_7_ =l= 0 ;
c21_22_10__hi.. psi_bar_0_1_0_1_ + (-1) =l= 0 ;
c21_22_11__hi.. psi_bar_0_1_0_1_ - beta_0_1_0_9_ =l= 0 ;
c21_22_12__hi.. 1 - psi_bar_0_1_0_1_ - (5 - (1 + beta_0_1_0_6_ + beta_0_1_0_7_ + 1 + beta_0_1_0_9_)) =l= 0 ;
c21_22_13__hi.. psi_bar_0_1_0_2_ + (-1) =l= 0 ;
c21_22_14__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_11_ =l= 0 ;
c21_22_15__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_12_ =l= 0 ;
c21_22_16__hi.. psi_bar_0_1_0_2_ + (-1) =l= 0 ;
c21_22_17__hi.. psi_bar_0_1_0_2_ - beta_0_1_0_14_ =l= 0 ;
c21_22_18__hi.. 1 - psi_bar_0_1_0_2_ - (5 - (1 + beta_0_1_0_11_ + beta_0_1_0_12_ + 1 + beta_0_1_0_14_)) =l= 0 ;
c21_22_19__hi.. psi_bar_0_1_0_3_ + (-1) =l= 0 ;
c21_22_20__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_16_ =l= 0 ;
c21_22_21__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_17_ =l= 0 ;
c21_22_22__hi.. psi_bar_0_1_0_3_ + (-1) =l= 0 ;
c21_22_23__hi.. psi_bar_0_1_0_3_ - beta_0_1_0_19_ =l= 0 ;
c21_22_24__hi.. 1 - psi_bar_0_1_0_3_ - (5 - (1 + beta_0_1_0_16_ + beta_0_1_0_17_ + 1 + beta_0_1_0_19_)) =l= 0 ;
c21_22_25__hi.. psi_bar_0_1_0_4_ + (-1) =l= 0 ;
c21_22_26__hi.. psi_bar_0_1_0_4_ + (-1) =l= 0 ;
c21_22_27__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_22_ =l= 0 ;
c21_22_28__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_23_ =l= 0 ;
c21_22_29__hi.. psi_bar_0_1_0_4_ - beta_0_1_0_24_ =l= 0 ;
c21_22_30__hi.. 1 - psi_bar_0_1_0_4_ - (5 - (1 + 1 + beta_0_1_0_22_ + beta_0_1_0_23_ + beta_0_1_0_24_)) =l= 0 ;
c21_22_31__hi.. psi_bar_0_1_0_5_ + (-1) =l= 0 ;
c21_22_32__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_26_ =l= 0 ;
c21_22_33__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_27_ =l= 0 ;
c21_22_34__hi.. psi_bar_0_1_0_5_ + (-1) =l= 0 ;
c21_22_35__hi.. psi_bar_0_1_0_5_ - beta_0_1_0_29_ =l= 0 ;
c21_22_36__hi.. 1 - psi_bar_0_1_0_5_ - (5 - (1 + beta_0_1_0_26_ + beta_0_1_0_27_ + 1 + beta_0_1_0_29_)) =l= 0 ;
c21_22_37__hi.. psi_bar_0_1_0_6_ + (-1) =l= 0 ;
c21_22_38__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_31_ =l= 0 ;
c21_22_39__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_32_ =l= 0 ;
c21_22_40__hi.. psi_bar_0_1_0_6_ + (-1) =l= 0 ;
c21_22_41__hi.. psi_bar_0_1_0_6_ - beta_0_1_0_34_ =l= 0 ;
c21_22_42__hi.. 1 - psi_bar_0_1_0_6_ - (5 - (1 + beta_0_1_0_31_ + beta_0_1_0_32_ + 1 + beta_0_1_0_34_)) =l= 0 ;
c21_22_43__hi.. psi_bar_0_1_0_7_ + (-1) =l= 0 ;
c21_22_44__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_36_ =l= 0 ;
c21_22_45__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_37_ =l= 0 ;
c21_22_46__hi.. psi_bar_0_1_0_7_ + (-1) =l= 0 ;
c21_22_47__hi.. psi_bar_0_1_0_7_ - beta_0_1_0_39_ =l= 0 ;
c21_22_48__hi.. 1 - psi_bar_0_1_0_7_ - (5 - (1 + beta_0_1_0_36_ + beta_0_1_0_37_ + 1 + beta_0_1_0_39_)) =l= 0 ;
c21_22_49__hi.. psi_bar_0_1_1_0_ + (-1) =l= 0 ;
c21_22_50__hi.. psi_bar_0_1_1_0_ + (-1) =l= 0 ;
c21_22_51__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_2_ =l= 0 ;
c21_22_52__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_3_ =l= 0 ;
c21_22_53__hi.. psi_bar_0_1_1_0_ - beta_0_1_1_4_ =l= 0 ;
c21_22_54__hi.. 1 - psi_bar_0_1_1_0_ - (5 - (1 + 1 + beta_0_1_1_2_ + beta_0_1_1_3_ + beta_0_1_1_4_)) =l= 0 ;
c21_22_55__hi.. psi_bar_0_1_1_1_ + (-1) =l= 0 ;
c21_22_56__hi.. psi_bar_0_1_1_1_ + (-1) =l= 0 ;
c21_22_57__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_7_ =l= 0 ;
c21_22_58__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_8_ =l= 0 ;
c21_22_59__hi.. psi_bar_0_1_1_1_ - beta_0_1_1_9_ =l= 0 ;
c21_22_60__hi.. 1 - psi_bar_0_1_1_1_ - (5 - (1 + 1 + beta_0_1_1_7_ + beta_0_1_1_8_ + beta_0_1_1_9_)) =l= 0 ;
c21_22_61__hi.. psi_bar_0_1_1_2_ + (-1) =l= 0 ;
c21_22_62__hi.. psi_bar_0_1_1_2_ + (-1) =l= 0 ;
c21_22_63__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_12_ =l= 0 ;
c21_22_64__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_13_ =l= 0 ;
c21_22_65__hi.. psi_bar_0_1_1_2_ - beta_0_1_1_14_ =l= 0 ;
c21_22_66__hi.. 1 - psi_bar_0_1_1_2_ - (5 - (1 + 1 + beta_0_1_1_12_ + beta_0_1_1_13_ + beta_0_1_1_14_)) =l= 0 ;
c21_22_67__hi.. psi_bar_0_1_1_3_ + (-1) =l= 0 ;
c21_22_68__hi.. psi_bar_0_1_1_3_ + (-1) =l= 0 ;
c21_22_69__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_17_ =l= 0 ;
c21_22_70__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_18_ =l= 0 ;
c21_22_71__hi.. psi_bar_0_1_1_3_ - beta_0_1_1_19_ =l= 0 ;
c21_22_72__hi.. 1 - psi_bar_0_1_1_3_ - (5 - (1 + 1 + beta_0_1_1_17_ + beta_0_1_1_18_ + beta_0_1_1_19_)) =l= 0 ;
c21_22_73__hi.. psi_bar_0_1_1_4_ + (-1) =l= 0 ;
c21_22_74__hi.. psi_bar_0_1_1_4_ + (-1) =l= 0 ;
c21_22_75__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_22_ =l= 0 ;
c21_22_76__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_23_ =l= 0 ;
c21_22_77__hi.. psi_bar_0_1_1_4_ - beta_0_1_1_24_ =l= 0 ;
c21_22_78__hi.. 1 - psi_bar_0_1_1_4_ - (5 - (1 + 1 + beta_0_1_1_22_ + beta_0_1_1_23_ + beta_0_1_1_24_)) =l= 0 ;
c21_22_79__hi.. psi_bar_0_1_1_5_ + (-1) =l= 0 ;
c21_22_80__hi.. psi_bar_0_1_1_5_ + (-1) =l= 0 ;
c21_22_81__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_27_ =l= 0 ;
c21_22_82__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_28_ =l= 0 ;
c21_22_83__hi.. psi_bar_0_1_1_5_ - beta_0_1_1_29_ =l= 0 ;
c21_22_84__hi.. 1 - psi_bar_0_1_1_5_ - (5 - (1 + 1 + beta_0_1_1_27_ + beta_0_1_1_28_ + beta_0_1_1_29_)) =l= 0 ;
c21_22_85__hi.. psi_bar_0_1_1_6_ + (-1) =l= 0 ;
c21_22_86__hi.. psi_bar_0_1_1_6_ + (-1) =l= 0 ;
c21_22_87__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_32_ =l= 0 ;
c21_22_88__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_33_ =l= 0 ;
c21_22_89__hi.. psi_bar_0_1_1_6_ - beta_0_1_1_34_ =l= 0 ;
c21_22_90__hi.. 1 - psi_bar_0_1_1_6_ - (5 - (1 + 1 + beta_0_1_1_32_ + beta_0_1_1_33_ + beta_0_1_1_34_)) =l= 0 ;
c21_22_91__hi.. psi_bar_0_1_1_7_ + (-1) =l= 0 ;
c21_22_92__hi.. psi_bar_0_1_1_7_ + (-1) =l= 0 ;
c21_22_93__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_37_ =l= 0 ;
c21_22_94__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_38_ =l= 0 ;
c21_22_95__hi.. psi_bar_0_1_1_7_ - beta_0_1_1_39_ =l= 0 ;
c21_22_96__hi.. 1 - psi_bar_0_1_1_7_ - (5 - (1 + 1 + beta_0_1_1_37_ + beta_0_1_1_38_ + beta_0_1_1_39_)) =l= 0 ;
c21_22_97__hi.. psi_bar_0_1_2_0_ + (-1) =l= 0 ;
c21_22_98__hi.. psi_bar_0_1_2_0_ + (-1) =l= 0 ;
c21_22_99__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_2_ =l= 0 ;
c21_22_100__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_3_ =l= 0 ;
c21_22_101__hi.. psi_bar_0_1_2_0_ - beta_0_1_2_4_ =l= 0 ;
c21_22_102__hi.. 1 - psi_bar_0_1_2_0_ - (5 - (1 + 1 + beta_0_1_2_2_ + beta_0_1_2_3_ + beta_0_1_2_4_)) =l= 0 ;
c21_22_103__hi.. psi_bar_0_1_2_1_ + (-1) =l= 0 ;
c21_22_104__hi.. psi_bar_0_1_2_1_ + (-1) =l= 0 ;
c21_22_105__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_7_ =l= 0 ;
c21_22_106__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_8_ =l= 0 ;
c21_22_107__hi.. psi_bar_0_1_2_1_ - beta_0_1_2_9_ =l= 0 ;
c21_22_108__hi.. 1 - psi_bar_0_1_2_1_ - (5 - (1 + 1 + beta_0_1_2_7_ + beta_0_1_2_8_ + beta_0_1_2_9_)) =l= 0 ;
c21_22_109__hi.. psi_bar_0_1_2_2_ + (-1) =l= 0 ;
c21_22_110__hi.. psi_bar_0_1_2_2_ + (-1) =l= 0 ;
c21_22_111__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_12_ =l= 0 ;
c21_22_112__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_13_ =l= 0 ;
c21_22_113__hi.. psi_bar_0_1_2_2_ - beta_0_1_2_14_ =l= 0 ;
c21_22_114__hi.. 1 - psi_bar_0_1_2_2_ - (5 - (1 + 1 + beta_0_1_2_12_ + beta_0_1_2_13_ + beta_0_1_2_14_)) =l= 0 ;
c21_22_115__hi.. psi_bar_0_1_2_3_ + (-1) =l= 0 ;
c21_22_116__hi.. psi_bar_0_1_2_3_ + (-1) =l= 0 ;
c21_22_117__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_17_ =l= 0 ;
c21_22_118__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_18_ =l= 0 ;
c21_22_119__hi.. psi_bar_0_1_2_3_ - beta_0_1_2_19_ =l= 0 ;
c21_22_120__hi.. 1 - psi_bar_0_1_2_3_ - (5 - (1 + 1 + beta_0_1_2_17_ + beta_0_1_2_18_ + beta_0_1_2_19_)) =l= 0 ;
c21_22_121__hi.. psi_bar_0_1_2_4_ + (-1) =l= 0 ;
c21_22_122__hi.. psi_bar_0_1_2_4_ + (-1) =l= 0 ;
c21_22_123__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_22_ =l= 0 ;
c21_22_124__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_23_ =l= 0 ;
c21_22_125__hi.. psi_bar_0_1_2_4_ - beta_0_1_2_24_ =l= 0 ;
c21_22_126__hi.. 1 - psi_bar_0_1_2_4_ - (5 - (1 + 1 + beta_0_1_2_22_ + beta_0_1_2_23_ + beta_0_1_2_24_)) =l= 0 ;
c21_22_127__hi.. psi_bar_0_1_2_5_ + (-1) =l= 0 ;
c21_22_128__hi.. psi_bar_0_1_2_5_ + (-1) =l= 0 ;
c21_22_129__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_27_ =l= 0 ;
c21_22_130__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_28_ =l= 0 ;
c21_22_131__hi.. psi_bar_0_1_2_5_ - beta_0_1_2_29_ =l= 0 ;
c21_22_132__hi.. 1 - psi_bar_0_1_2_5_ - (5 - (1 + 1 + beta_0_1_2_27_ + beta_0_1_2_28_ + beta_0_1_2_29_)) =l= 0 ;
c21_22_133__hi.. psi_bar_0_1_2_6_ + (-1) =l= 0 ;
c21_22_134__hi.. psi_bar_0_1_2_6_ + (-1) =l= 0 ;
c21_22_135__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_32_ =l= 0 ;
c21_22_136__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_33_ =l= 0 ;
c21_22_137__hi.. psi_bar_0_1_2_6_ - beta_0_1_2_34_ =l= 0 ;
c21_22_138__hi.. 1 - psi_bar_0_1_2_6_ - (5 - (1 + 1 + beta_0_1_2_32_ + beta_0_1_2_33_ + beta_0_1_2_34_)) =l= 0 ;
c21_22_139__hi.. psi_bar_0_1_2_7_ + (-1) =l= 0 ;
c21_22_140__hi.. psi_bar_0_1_2_7_ + (-1) =l= 0 ;
c21_22_141__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_37_ =l= 0 ;
c21_22_142__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_38_ =l= 0 ;
c21_22_143__hi.. psi_bar_0_1_2_7_ - beta_0_1_2_39_ =l= 0 ;
c21_22_144__hi.. 1 - psi_bar_0_1_2_7_ - (5 - (1 + 1 + beta_0_1_2_37_ + beta_0_1_2_38_ + beta_0_1_2_39_)) =l= 0 ;
c21_22_145__hi.. psi_bar_0_2_0_0_ + (-1) =l= 0 ;
c21_22_146__hi.. psi_bar_0_2_0_0_ + (-1) =l= 0 ;
c21_22_147__hi.. psi_bar_0_2_0_0_ - beta_0_2_0_2_ =l= 0 ;
c21_22_148__hi.. psi_bar_0_2_0_0_ - beta_0_2_0_3_ =l= 0 ;
c21_22_149__hi.. psi_bar_0_2_0_0_ - beta_0_2_0_4_ =l= 0 ;
c21_22_150__hi.. 1 - psi_bar_0_2_0_0_ - (5 - (1 + 1 + beta_0_2_0_2_ + beta_0_2_0_3_ + beta_0_2_0_4_)) =l= 0 ;
c21_22_151__hi.. psi_bar_0_2_0_1_ + (-1) =l= 0 ;
c21_22_152__hi.. psi_bar_0_2_0_1_ - beta_0_2_0_6_ =l= 0 ;
c21_22_153__hi.. psi_bar_0_2_0_1_ - beta_0_2_0_7_ =l= 0 ;
c21_22_154__hi.. psi_bar_0_2_0_1_ + (-1) =l= 0 ;
c21_22_155__hi.. psi_bar_0_2_0_1_ - beta_0_2_0_9_ =l= 0 ;
c21_22_156__hi.. 1 - psi_bar_0_2_0_1_ - (5 - (1 + beta_0_2_0_6_ + beta_0_2_0_7_ + 1 + beta_0_2_0_9_)) =l= 0 ;
c21_22_157__hi.. psi_bar_0_2_0_2_ + (-1) =l= 0 ;
c21_22_158__hi.. psi_bar_0_2_0_2_ - beta_0_2_0_11_ =l= 0 ;
c21_22_159__hi.. psi_bar_0_2_0_2_ - beta_0_2_0_12_ =l= 0 ;
c21_22_160__hi.. psi_bar_0_2_0_2_ + (-1) =l= 0 ;
c21_22_161__hi.. psi_bar_0_2_0_2_ - beta_0_2_0_14_ =l= 0 ;
c21_22_162__hi.. 1 - psi_bar_0_2_0_2_ - (5 - (1 + beta_0_2_0_11_ + beta_0_2_0_12_ + 1 + beta_0_2_0_14_)) =l= 0 ;
c21_22_163__hi.. psi_bar_0_2_0_3_ + (-1) =l= 0 ;
c21_22_164__hi.. psi_bar_0_2_0_3_ - beta_0_2_0_16_ =l= 0 ;
c21_22_165__hi.. psi_bar_0_2_0_3_ - beta_0_2_0_17_ =l= 0 ;
c21_22_166__hi.. psi_bar_0_2_0_3_ + (-1) =l= 0 ;
c21_22_167__hi.. psi_bar_0_2_0_3_ - beta_0_2_0_19_ =l= 0 ;
c21_22_168__hi.. 1 - psi_bar_0_2_0_3_ - (5 - (1 + beta_0_2_0_16_ + beta_0_2_0_17_ + 1 + beta_0_2_0_19_)) =l= 0 ;
c21_22_169__hi.. psi_bar_0_2_0_4_ + (-1) =l= 0 ;
c21_22_170__hi.. psi_bar_0_2_0_4_ + (-1) =l= 0 ;
c21_22_171__hi.. psi_bar_0_2_0_4_ - beta_0_2_0_22_ =l= 0 ;
c21_22_172__hi.. psi_bar_0_2_0_4_ - beta_0_2_0_23_ =l= 0 ;
c21_22_173__hi.. psi_bar_0_2_0_4_ - beta_0_2_0_24_ =l= 0 ;
c21_22_174__hi.. 1 - psi_bar_0_2_0_4_ - (5 - (1 + 1 + beta_0_2_0_22_ + beta_0_2_0_23_ + beta_0_2_0_24_)) =l= 0 ;
c21_22_175__hi.. psi_bar_0_2_0_5_ + (-1) =l= 0 ;
c21_22_176__hi.. psi_bar_0_2_0_5_ - beta_0_2_0_26_ =l= 0 ;
c21_22_177__hi.. psi_bar_0_2_0_5_ - beta_0_2_0_27_ =l= 0 ;
c21_22_178__hi.. psi_bar_0_2_0_5_ + (-1) =l= 0 ;
c21_22_179__hi.. psi_bar_0_2_0_5_ - beta_0_2_0_29_ =l= 0 ;
c21_22_180__hi.. 1 - psi_bar_0_2_0_5_ - (5 - (1 + beta_0_2_0_26_ + beta_0_2_0_27_ + 1 + beta_0_2_0_29_)) =l= 0 ;
c21_22_181__hi.. psi_bar_0_2_0_6_ + (-1) =l= 0 ;
c21_22_182__hi.. psi_bar_0_2_0_6_ - beta_0_2_0_31_ =l= 0 ;
c21_22_183__hi.. psi_bar_0_2_0_6_ - beta_0_2_0_32_ =l= 0 ;
c21_22_184__hi.. psi_bar_0_2_0_6_ + (-1) =l= 0 ;
c21_22_185__hi.. psi_bar_0_2_0_6_ - beta_0_2_0_34_ =l= 0 ;
c21_22_186__hi.. 1 - psi_bar_0_2_0_6_ - (5 - (1 + beta_0_2_0_31_ + beta_0_2_0_32_ + 1 + beta_0_2_0_34_)) =l= 0 ;
c21_22_187__hi.. psi_bar_0_2_0_7_ + (-1) =l= 0 ;
c21_22_188__hi.. psi_bar_0_2_0_7_ - beta_0_2_0_36_ =l= 0 ;
c21_22_189__hi.. psi_bar_0_2_0_7_ - beta_0_2_0_37_ =l= 0 ;
c21_22_190__hi.. psi_bar_0_2_0_7_ + (-1) =l= 0 ;
c21_22_191__hi.. psi_bar_0_2_0_7_ - beta_0_2_0_39_ =l= 0 ;
c21_22_192__hi.. 1 - psi_bar_0_2_0_7_ - (5 - (1 + beta_0_2_0_36_ + beta_0_2_0_37_ + 1 + beta_0_2_0_39_)) =l= 0 ;
c21_22_193__hi.. psi_bar_0_2_1_0_ + (-1) =l= 0 ;
c21_22_194__hi.. psi_bar_0_2_1_0_ + (-1) =l= 0 ;
c21_22_195__hi.. psi_bar_0_2_1_0_ - beta_0_2_1_2_ =l= 0 ;
c21_22_196__hi.. psi_bar_0_2_1_0_ - beta_0_2_1_3_ =l= 0 ;
c21_22_197__hi.. psi_bar_0_2_1_0_ - beta_0_2_1_4_ =l= 0 ;
c21_22_198__hi.. 1 - psi_bar_0_2_1_0_ - (5 - (1 + 1 + beta_0_2_1_2_ + beta_0_2_1_3_ + beta_0_2_1_4_)) =l= 0 ;
c21_22_199__hi.. psi_bar_0_2_1_1_ + (-1) =l= 0 ;
c21_22_200__hi.. psi_bar_0_2_1_1_ + (-1) =l= 0 ;
c21_22_201__hi.. psi_bar_0_2_1_1_ - beta_0_2_1_7_ =l= 0 ;
c21_22_202__hi.. psi_bar_0_2_1_1_ - beta_0_2_1_8_ =l= 0 ;
c21_22_203__hi.. psi_bar_0_2_1_1_ - beta_0_2_1_9_ =l= 0 ;
c21_22_204__hi.. 1 - psi_bar_0_2_1_1_ - (5 - (1 + 1 + beta_0_2_1_7_ + beta_0_2_1_8_ + beta_0_2_1_9_)) =l= 0 ;
c21_22_205__hi.. psi_bar_0_2_1_2_ + (-1) =l= 0 ;
c21_22_206__hi.. psi_bar_0_2_1_2_ + (-1) =l= 0 ;
c21_22_207__hi.. psi_bar_0_2_1_2_ - beta_0_2_1_12_ =l= 0 ;
c21_22_208__hi.. psi_bar_0_2_1_2_ - beta_0_2_1_13_ =l= 0 ;
c21_22_209__hi.. psi_bar_0_2_1_2_ - beta_0_2_1_14_ =l= 0 ;
c21_22_210__hi.. 1 - psi_bar_0_2_1_2_ - (5 - (1 + 1 + beta_0_2_1_12_ + beta_0_2_1_13_ + beta_0_2_1_14_)) =l= 0 ;
c21_22_211__hi.. psi_bar_0_2_1_3_ + (-1) =l= 0 ;
c21_22_212__hi.. psi_bar_0_2_1_3_ + (-1) =l= 0 ;
c21_22_213__hi.. psi_bar_0_2_1_3_ - beta_0_2_1_17_ =l= 0 ;
c21_22_214__hi.. psi_bar_0_2_1_3_ - beta_0_2_1_18_ =l= 0 ;
c21_22_215__hi.. psi_bar_0_2_1_3_ - beta_0_2_1_19_ =l= 0 ;
c21_22_216__hi.. 1 - psi_bar_0_2_1_3_ - (5 - (1 + 1 + beta_0_2_1_17_ + beta_0_2_1_18_ + beta_0_2_1_19_)) =l= 0 ;
c21_22_217__hi.. psi_bar_0_2_1_4_ + (-1) =l= 0 ;
c21_22_218__hi.. psi_bar_0_2_1_4_ + (-1) =l= 0 ;
c21_22_219__hi.. psi_bar_0_2_1_4_ - beta_0_2_1_22_ =l= 0 ;
c21_22_220__hi.. psi_bar_0_2_1_4_ - beta_0_2_1_23_ =l= 0 ;
c21_22_221__hi.. psi_bar_0_2_1_4_ - beta_0_2_1_24_ =l= 0 ;
c21_22_222__hi.. 1 - psi_bar_0_2_1_4_ - (5 - (1 + 1 + beta_0_2_1_22_ + beta_0_2_1_23_ + beta_0_2_1_24_)) =l= 0 ;
c21_22_223__hi.. psi_bar_0_2_1_5_ + (-1) =l= 0 ;
c21_22_224__hi.. psi_bar_0_2_1_5_ + (-1) =l= 0 ;
c21_22_225__hi.. psi_bar_0_2_1_5_ - beta_0_2_1_27_ =l= 0 ;
c21_22_226__hi.. psi_bar_0_2_1_5_ - beta_0_2_1_28_ =l= 0 ;
c21_22_227__hi.. psi_bar_0_2_1_5_ - beta_0_2_1_29_ =l= 0 ;
c21_22_228__hi.. 1 - psi_bar_0_2_1_5_ - (5 - (1 + 1 + beta_0_2_1_27_ + beta_0_2_1_28_ + beta_0_2_1_29_)) =l= 0 ;
c21_22_229__hi.. psi_bar_0_2_1_6_ + (-1) =l= 0 ;
c21_22_230__hi.. psi_bar_0_2_1_6_ + (-1) =l= 0 ;
c21_22_231__hi.. psi_bar_0_2_1_6_ - beta_0_2_1_32_ =l= 0 ;
c21_22_232__hi.. psi_bar_0_2_1_6_ - beta_0_2_1_33_ =l= 0 ;
c21_22_233__hi.. psi_bar_0_2_1_6_ - beta_0_2_1_34_ =l= 0 ;
c21_22_234__hi.. 1 - psi_bar_0_2_1_6_ - (5 - (1 + 1 + beta_0_2_1_32_ + beta_0_2_1_33_ + beta_0_2_1_34_)) =l= 0 ;
c21_22_235__hi.. psi_bar_0_2_1_7_ + (-1) =l= 0 ;
c21_22_236__hi.. psi_bar_0_2_1_7_ + (-1) =l= 0 ;
c21_22_237__hi.. psi_bar_0_2_1_7_ - beta_0_2_1_37_ =l= 0 ;
c21_22_238__hi.. psi_bar_0_2_1_7_ - beta_0_2_1_38_ =l= 0 ;
c21_22_239__hi.. psi_bar_0_2_1_7_ - beta_0_2_1_39_ =l= 0 ;
c21_22_240__hi.. 1 - psi_bar_0_2_1_7_ - (5 - (1 + 1 + beta_0_2_1_37_ + beta_0_2_1_38_ + beta_0_2_1_39_)) =l= 0 ;
c21_22_241__hi.. psi_bar_0_2_2_0_ + (-1) =l= 0 ;
c21_22_242__hi.. psi_bar_0_2_2_0_ + (-1) =l= 0 ;
c21_22_243__hi.. psi_bar_0_2_2_0_ - beta_0_2_2_2_ =l= 0 ;
c21_22_244__hi.. psi_bar_0_2_2_0_ - beta_0_2_2_3_ =l= 0 ;
c21_22_245__hi.. psi_bar_0_2_2_0_ - beta_0_2_2_4_ =l= 0 ;
c21_22_246__hi.. 1 - psi_bar_0_2_2_0_ - (5 - (1 + 1 + beta_0_2_2_2_ + beta_0_2_2_3_ + beta_0_2_2_4_)) =l= 0 ;
c21_22_247__hi.. psi_bar_0_2_2_1_ + (-1) =l= 0 ;
c21_22_248__hi.. psi_bar_0_2_2_1_ + (-1) =l= 0 ;
c21_22_249__hi.. psi_bar_0_2_2_1_ - beta_0_2_2_7_ =l= 0 ;
c21_22_250__hi.. psi_bar_0_2_2_1_ - beta_0_2_2_8_ =l= 0 ;
c21_22_251__hi.. psi_bar_0_2_2_1_ - beta_0_2_2_9_ =l= 0 ;
c21_22_252__hi.. 1 - psi_bar_0_2_2_1_ - (5 - (1 + 1 + beta_0_2_2_7_ + beta_0_2_2_8_ + beta_0_2_2_9_)) =l= 0 ;
c21_22_253__hi.. psi_bar_0_2_2_2_ + (-1) =l= 0 ;
c21_22_254__hi.. psi_bar_0_2_2_2_ + (-1) =l= 0 ;
c21_22_255__hi.. psi_bar_0_2_2_2_ - beta_0_2_2_12_ =l= 0 ;
c21_22_256__hi.. psi_bar_0_2_2_2_ - beta_0_2_2_13_ =l= 0 ;
c21_22_257__hi.. psi_bar_0_2_2_2_ - beta_0_2_2_14_ =l= 0 ;
c21_22_258__hi.. 1 - psi_bar_0_2_2_2_ - (5 - (1 + 1 + beta_0_2_2_12_ + beta_0_2_2_13_ + beta_0_2_2_14_)) =l= 0 ;
c21_22_259__hi.. psi_bar_0_2_2_3_ + (-1) =l= 0 ;
c21_22_260__hi.. psi_bar_0_2_2_3_ + (-1) =l= 0 ;
c21_22_261__hi.. psi_bar_0_2_2_3_ - beta_0_2_2_17_ =l= 0 ;
c21_22_262__hi.. psi_bar_0_2_2_3_ - beta_0_2_2_18_ =l= 0 ;
c21_22_263__hi.. psi_bar_0_2_2_3_ - beta_0_2_2_19_ =l= 0 ;
c21_22_264__hi.. 1 - psi_bar_0_2_2_3_ - (5 - (1 + 1 + beta_0_2_2_17_ + beta_0_2_2_18_ + beta_0_2_2_19_)) =l= 0 ;
c21_22_265__hi.. psi_bar_0_2_2_4_ + (-1) =l= 0 ;
c21_22_266__hi.. psi_bar_0_2_2_4_ + (-1) =l= 0 ;
c21_22_267__hi.. psi_bar_0_2_2_4_ - beta_0_2_2_22_ =l= 0 ;
c21_22_268__hi.. psi_bar_0_2_2_4_ - beta_0_2_2_23_ =l= 0 ;
c21_22_269__hi.. psi_bar_0_2_2_4_ - beta_0_2_2_24_ =l= 0 ;
c21_22_270__hi.. 1 - psi_bar_0_2_2_4_ - (5 - (1 + 1 + beta_0_2_2_22_ + beta_0_2_2_23_ + beta_0_2_2_24_)) =l= 0 ;
c21_22_271__hi.. psi_bar_0_2_2_5_ + (-1) =l= 0 ;
c21_22_272__hi.. psi_bar_0_2_2_5_ + (-1) =l= 0 ;
c21_22_273__hi.. psi_bar_0_2_2_5_ - beta_0_2_2_27_ =l= 0 ;
c21_22_274__hi.. psi_bar_0_2_2_5_ - beta_0_2_2_28_ =l= 0 ;
c21_22_275__hi.. psi_bar_0_2_2_5_ - beta_0_2_2_29_ =l= 0 ;
c21_22_276__hi.. 1 - psi_bar_0_2_2_5_ - (5 - (1 + 1 + beta_0_2_2_27_ + beta_0_2_2_28_ + beta_0_2_2_29_)) =l= 0 ;
c21_22_277__hi.. psi_bar_0_2_2_6_ + (-1) =l= 0 ;
c21_22_278__hi.. psi_bar_0_2_2_6_ + (-1) =l= 0 ;
c21_22_279__hi.. psi_bar_0_2_2_6_ - beta_0_2_2_32_ =l= 0 ;
c21_22_280__hi.. psi_bar_0_2_2_6_ - beta_0_2_2_33_ =l= 0 ;
c21_22_281__hi.. psi_bar_0_2_2_6_ - beta_0_2_2_34_ =l= 0 ;
c21_22_282__hi.. 1 - psi_bar_0_2_2_6_ - (5 - (1 + 1 + beta_0_2_2_32_ + beta_0_2_2_33_ + beta_0_2_2_34_)) =l= 0 ;
c21_22_283__hi.. psi_bar_0_2_2_7_ + (-1) =l= 0 ;
c21_22_284__hi.. psi_bar_0_2_2_7_ + (-1) =l= 0 ;
c21_22_285__hi.. psi_bar_0_2_2_7_ - beta_0_2_2_37_ =l= 0 ;
c21_22_286__hi.. psi_bar_0_2_2_7_ - beta_0_2_2_38_ =l= 0 ;
c21_22_287__hi.. psi_bar_0_2_2_7_ - beta_0_2_2_39_ =l= 0 ;
c21_22_288__hi.. 1 - psi_bar_0_2_2_7_ - (5 - (1 + 1 + beta_0_2_2_37_ + beta_0_2_2_38_ + beta_0_2_2_39_)) =l= 0 ;
c24_25_1__hi.. psi_0_1_0_ - psi_bar_0_1_0_0_ =l= 0 ;
c24_25_2__hi.. psi_0_1_0_ - psi_bar_0_1_0_1_ =l= 0 ;
c24_25_3__hi.. psi_0_1_0_ - psi_bar_0_1_0_2_ =l= 0 ;
c24_25_4__hi.. psi_0_1_0_ - psi_bar_0_1_0_3_ =l= 0 ;
c24_25_5__hi.. psi_0_1_0_ - psi_bar_0_1_0_4_ =l= 0 ;
c24_25_6__hi.. psi_0_1_0_ - psi_bar_0_1_0_5_ =l= 0 ;
c24_25_7__hi.. psi_0_1_0_ - psi_bar_0_1_0_6_ =l= 0 ;
c24_25_8__hi.. psi_0_1_0_ - psi_bar_0_1_0_7_ =l= 0 ;
c24_25_9__hi.. 1 - psi_0_1_0_ - (8 - (psi_bar_0_1_0_0_ + psi_bar_0_1_0_1_ + psi_bar_0_1_0_2_ + psi_bar_0_1_0_3_ + psi_bar_0_1_0_4_ + psi_bar_0_1_0_5_ + psi_bar_0_1_0_6_ + psi_bar_0_1_0_7_)) =l= 0 ;
c24_25_10__hi.. psi_0_1_1_ - psi_bar_0_1_1_0_ =l= 0 ;
c24_25_11__hi.. psi_0_1_1_ - psi_bar_0_1_1_1_ =l= 0 ;
c24_25_12__hi.. psi_0_1_1_ - psi_bar_0_1_1_2_ =l= 0 ;
c24_25_13__hi.. psi_0_1_1_ - psi_bar_0_1_1_3_ =l= 0 ;
c24_25_14__hi.. psi_0_1_1_ - psi_bar_0_1_1_4_ =l= 0 ;
c24_25_15__hi.. psi_0_1_1_ - psi_bar_0_1_1_5_ =l= 0 ;
c24_25_16__hi.. psi_0_1_1_ - psi_bar_0_1_1_6_ =l= 0 ;
c24_25_17__hi.. psi_0_1_1_ - psi_bar_0_1_1_7_ =l= 0 ;
c24_25_18__hi.. 1 - psi_0_1_1_ - (8 - (psi_bar_0_1_1_0_ + psi_bar_0_1_1_1_ + psi_bar_0_1_1_2_ + psi_bar_0_1_1_3_ + psi_bar_0_1_1_4_ + psi_bar_0_1_1_5_ + psi_bar_0_1_1_6_ + psi_bar_0_1_1_7_)) =l= 0 ;
c24_25_19__hi.. psi_0_1_2_ - psi_bar_0_1_2_0_ =l= 0 ;
c24_25_20__hi.. psi_0_1_2_ - psi_bar_0_1_2_1_ =l= 0 ;
c24_25_21__hi.. psi_0_1_2_ - psi_bar_0_1_2_2_ =l= 0 ;
c24_25_22__hi.. psi_0_1_2_ - psi_bar_0_1_2_3_ =l= 0 ;
c24_25_23__hi.. psi_0_1_2_ - psi_bar_0_1_2_4_ =l= 0 ;
c24_25_24__hi.. psi_0_1_2_ - psi_bar_0_1_2_5_ =l= 0 ;
c24_25_25__hi.. psi_0_1_2_ - psi_bar_0_1_2_6_ =l= 0 ;
c24_25_26__hi.. psi_0_1_2_ - psi_bar_0_1_2_7_ =l= 0 ;
c24_25_27__hi.. 1 - psi_0_1_2_ - (8 - (psi_bar_0_1_2_0_ + psi_bar_0_1_2_1_ + psi_bar_0_1_2_2_ + psi_bar_0_1_2_3_ + psi_bar_0_1_2_4_ + psi_bar_0_1_2_5_ + psi_bar_0_1_2_6_ + psi_bar_0_1_2_7_)) =l= 0 ;
c24_25_28__hi.. psi_0_2_0_ - psi_bar_0_2_0_0_ =l= 0 ;
c24_25_29__hi.. psi_0_2_0_ - psi_bar_0_2_0_1_ =l= 0 ;
c24_25_30__hi.. psi_0_2_0_ - psi_bar_0_2_0_2_ =l= 0 ;
c24_25_31__hi.. psi_0_2_0_ - psi_bar_0_2_0_3_ =l= 0 ;
c24_25_32__hi.. psi_0_2_0_ - psi_bar_0_2_0_4_ =l= 0 ;
c24_25_33__hi.. psi_0_2_0_ - psi_bar_0_2_0_5_ =l= 0 ;
c24_25_34__hi.. psi_0_2_0_ - psi_bar_0_2_0_6_ =l= 0 ;
c24_25_35__hi.. psi_0_2_0_ - psi_bar_0_2_0_7_ =l= 0 ;
c24_25_36__hi.. 1 - psi_0_2_0_ - (8 - (psi_bar_0_2_0_0_ + psi_bar_0_2_0_1_ + psi_bar_0_2_0_2_ + psi_bar_0_2_0_3_ + psi_bar_0_2_0_4_ + psi_bar_0_2_0_5_ + psi_bar_0_2_0_6_ + psi_bar_0_2_0_7_)) =l= 0 ;
c24_25_37__hi.. psi_0_2_1_ - psi_bar_0_2_1_0_ =l= 0 ;
c24_25_38__hi.. psi_0_2_1_ - psi_bar_0_2_1_1_ =l= 0 ;
c24_25_39__hi.. psi_0_2_1_ - psi_bar_0_2_1_2_ =l= 0 ;
c24_25_40__hi.. psi_0_2_1_ - psi_bar_0_2_1_3_ =l= 0 ;
c24_25_41__hi.. psi_0_2_1_ - psi_bar_0_2_1_4_ =l= 0 ;
c24_25_42__hi.. psi_0_2_1_ - psi_bar_0_2_1_5_ =l= 0 ;
c24_25_43__hi.. psi_0_2_1_ - psi_bar_0_2_1_6_ =l= 0 ;
c24_25_44__hi.. psi_0_2_1_ - psi_bar_0_2_1_7_ =l= 0 ;
c24_25_45__hi.. 1 - psi_0_2_1_ - (8 - (psi_bar_0_2_1_0_ + psi_bar_0_2_1_1_ + psi_bar_0_2_1_2_ + psi_bar_0_2_1_3_ + psi_bar_0_2_1_4_ + psi_bar_0_2_1_5_ + psi_bar_0_2_1_6_ + psi_bar_0_2_1_7_)) =l= 0 ;
c24_25_46__hi.. psi_0_2_2_ - psi_bar_0_2_2_0_ =l= 0 ;
c24_25_47__hi.. psi_0_2_2_ - psi_bar_0_2_2_1_ =l= 0 ;
c24_25_48__hi.. psi_0_2_2_ - psi_bar_0_2_2_2_ =l= 0 ;
c24_25_49__hi.. psi_0_2_2_ - psi_bar_0_2_2_3_ =l= 0 ;
c24_25_50__hi.. psi_0_2_2_ - psi_bar_0_2_2_4_ =l= 0 ;
c24_25_51__hi.. psi_0_2_2_ - psi_bar_0_2_2_5_ =l= 0 ;
c24_25_52__hi.. psi_0_2_2_ - psi_bar_0_2_2_6_ =l= 0 ;
c24_25_53__hi.. psi_0_2_2_ - psi_bar_0_2_2_7_ =l= 0 ;
c24_25_54__hi.. 1 - psi_0_2_2_ - (8 - (psi_bar_0_2_2_0_ + psi_bar_0_2_2_1_ + psi_bar_0_2_2_2_ + psi_bar_0_2_2_3_ + psi_bar_0_2_2_4_ + psi_bar_0_2_2_5_ + psi_bar_0_2_2_6_ + psi_bar_0_2_2_7_)) =l= 0 ;
segment_side_1__hi.. - (1 - omega_0_1_0_2_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_2__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_2_) =l= 0 ;
segment_side_3__hi.. - (1 - omega_0_1_0_3_)*227.85143358623969 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_4__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_3_) =l= 0 ;
segment_side_5__hi.. - (1 - omega_0_1_0_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_6__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_4_) =l= 0 ;
segment_side_7__hi.. - (1 - omega_0_1_0_6_)*188.1453664137603 - (x_0_1_ + 0 + (-400)) =l= 0 ;
segment_side_8__hi.. x_0_1_ + 0 + (-400) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_6_) =l= 0 ;
segment_side_9__hi.. - (1 - omega_0_1_0_7_)*294.33099565493239 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_10__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_7_) =l= 0 ;
segment_side_11__hi.. - (1 - omega_0_1_0_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_12__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_9_) =l= 0 ;
segment_side_13__hi.. - (1 - omega_0_1_0_11_)*358.1453664137603 - (x_0_1_ + 0 + (-570)) =l= 0 ;
segment_side_14__hi.. x_0_1_ + 0 + (-570) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_11_) =l= 0 ;
segment_side_15__hi.. - (1 - omega_0_1_0_12_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_16__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_12_) =l= 0 ;
segment_side_17__hi.. - (1 - omega_0_1_0_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_18__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_14_) =l= 0 ;
segment_side_19__hi.. - (1 - omega_0_1_0_16_)*578.14536641376026 - (x_0_1_ + 0 + (-790)) =l= 0 ;
segment_side_20__hi.. x_0_1_ + 0 + (-790) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_16_) =l= 0 ;
segment_side_21__hi.. - (1 - omega_0_1_0_17_)*304.33099565493239 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_22__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_17_) =l= 0 ;
segment_side_23__hi.. - (1 - omega_0_1_0_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_24__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_19_) =l= 0 ;
segment_side_25__hi.. - (1 - omega_0_1_0_22_)*594.33099565493239 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_26__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_22_) =l= 0 ;
segment_side_27__hi.. - (1 - omega_0_1_0_23_)*217.85143358623969 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_28__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_23_) =l= 0 ;
segment_side_29__hi.. - (1 - omega_0_1_0_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_30__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_24_) =l= 0 ;
segment_side_31__hi.. - (1 - omega_0_1_0_26_)*178.1453664137603 - (x_0_1_ + 0 + (-390)) =l= 0 ;
segment_side_32__hi.. x_0_1_ + 0 + (-390) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_26_) =l= 0 ;
segment_side_33__hi.. - (1 - omega_0_1_0_27_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_34__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_27_) =l= 0 ;
segment_side_35__hi.. - (1 - omega_0_1_0_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_36__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_29_) =l= 0 ;
segment_side_37__hi.. - (1 - omega_0_1_0_31_)*348.1453664137603 - (x_0_1_ + 0 + (-560)) =l= 0 ;
segment_side_38__hi.. x_0_1_ + 0 + (-560) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_31_) =l= 0 ;
segment_side_39__hi.. - (1 - omega_0_1_0_32_)*604.33099565493239 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_40__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_32_) =l= 0 ;
segment_side_41__hi.. - (1 - omega_0_1_0_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_42__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_34_) =l= 0 ;
segment_side_43__hi.. - (1 - omega_0_1_0_36_)*568.14536641376026 - (x_0_1_ + 0 + (-780)) =l= 0 ;
segment_side_44__hi.. x_0_1_ + 0 + (-780) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_36_) =l= 0 ;
segment_side_45__hi.. - (1 - omega_0_1_0_37_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_46__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_37_) =l= 0 ;
segment_side_47__hi.. - (1 - omega_0_1_0_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_48__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_0_39_) =l= 0 ;
segment_side_49__hi.. - (1 - omega_0_1_1_2_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_50__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_2_) =l= 0 ;
segment_side_51__hi.. - (1 - omega_0_1_1_3_)*227.85143358623969 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_52__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_3_) =l= 0 ;
segment_side_53__hi.. - (1 - omega_0_1_1_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_54__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_4_) =l= 0 ;
segment_side_55__hi.. - (1 - omega_0_1_1_7_)*294.33099565493239 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_56__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_7_) =l= 0 ;
segment_side_57__hi.. - (1 - omega_0_1_1_8_)*27.851433586239693 - (-x_0_1_ + 0 + 260) =l= 0 ;
segment_side_58__hi.. -x_0_1_ + 0 + 260 - ((-9.9999999999999995e-07) + 48.14536741376031*omega_0_1_1_8_) =l= 0 ;
segment_side_59__hi.. - (1 - omega_0_1_1_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_60__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_9_) =l= 0 ;
segment_side_61__hi.. - (1 - omega_0_1_1_12_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_62__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_12_) =l= 0 ;
segment_side_63__hi.. - (1 - omega_0_1_1_13_)*0 - (-x_0_1_ + 0 + 470) =l= 0 ;
segment_side_64__hi.. -x_0_1_ + 0 + 470 - ((-9.9999999999999995e-07) + 258.1453674137603*omega_0_1_1_13_) =l= 0 ;
segment_side_65__hi.. - (1 - omega_0_1_1_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_66__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_14_) =l= 0 ;
segment_side_67__hi.. - (1 - omega_0_1_1_17_)*304.33099565493239 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_68__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_17_) =l= 0 ;
segment_side_69__hi.. - (1 - omega_0_1_1_18_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_70__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.1453674137603*omega_0_1_1_18_) =l= 0 ;
segment_side_71__hi.. - (1 - omega_0_1_1_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_72__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_19_) =l= 0 ;
segment_side_73__hi.. - (1 - omega_0_1_1_22_)*594.33099565493239 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_74__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_22_) =l= 0 ;
segment_side_75__hi.. - (1 - omega_0_1_1_23_)*217.85143358623969 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_76__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_23_) =l= 0 ;
segment_side_77__hi.. - (1 - omega_0_1_1_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_78__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_24_) =l= 0 ;
segment_side_79__hi.. - (1 - omega_0_1_1_27_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_80__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_27_) =l= 0 ;
segment_side_81__hi.. - (1 - omega_0_1_1_28_)*17.851433586239693 - (-x_0_1_ + 0 + 270) =l= 0 ;
segment_side_82__hi.. -x_0_1_ + 0 + 270 - ((-9.9999999999999995e-07) + 58.14536741376031*omega_0_1_1_28_) =l= 0 ;
segment_side_83__hi.. - (1 - omega_0_1_1_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_84__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_29_) =l= 0 ;
segment_side_85__hi.. - (1 - omega_0_1_1_32_)*604.33099565493239 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_86__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_32_) =l= 0 ;
segment_side_87__hi.. - (1 - omega_0_1_1_33_)*0 - (-x_0_1_ + 0 + 460) =l= 0 ;
segment_side_88__hi.. -x_0_1_ + 0 + 460 - ((-9.9999999999999995e-07) + 248.1453674137603*omega_0_1_1_33_) =l= 0 ;
segment_side_89__hi.. - (1 - omega_0_1_1_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_90__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_34_) =l= 0 ;
segment_side_91__hi.. - (1 - omega_0_1_1_37_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_92__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_37_) =l= 0 ;
segment_side_93__hi.. - (1 - omega_0_1_1_38_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_94__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.1453674137603*omega_0_1_1_38_) =l= 0 ;
segment_side_95__hi.. - (1 - omega_0_1_1_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_96__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_1_39_) =l= 0 ;
segment_side_97__hi.. - (1 - omega_0_1_2_2_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_98__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_2_) =l= 0 ;
segment_side_99__hi.. - (1 - omega_0_1_2_3_)*227.85143358623969 - (-x_0_1_ + 0 + 60) =l= 0 ;
segment_side_100__hi.. -x_0_1_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_3_) =l= 0 ;
segment_side_101__hi.. - (1 - omega_0_1_2_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_102__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_4_) =l= 0 ;
segment_side_103__hi.. - (1 - omega_0_1_2_7_)*294.33099565493239 - (0 + y_0_1_ + (-300)) =l= 0 ;
segment_side_104__hi.. 0 + y_0_1_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_7_) =l= 0 ;
segment_side_105__hi.. - (1 - omega_0_1_2_8_)*27.851433586239693 - (-x_0_1_ + 0 + 260) =l= 0 ;
segment_side_106__hi.. -x_0_1_ + 0 + 260 - ((-9.9999999999999995e-07) + 48.14536741376031*omega_0_1_2_8_) =l= 0 ;
segment_side_107__hi.. - (1 - omega_0_1_2_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_108__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_9_) =l= 0 ;
segment_side_109__hi.. - (1 - omega_0_1_2_12_)*284.33099565493239 - (0 + y_0_1_ + (-290)) =l= 0 ;
segment_side_110__hi.. 0 + y_0_1_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_12_) =l= 0 ;
segment_side_111__hi.. - (1 - omega_0_1_2_13_)*0 - (-x_0_1_ + 0 + 470) =l= 0 ;
segment_side_112__hi.. -x_0_1_ + 0 + 470 - ((-9.9999999999999995e-07) + 258.1453674137603*omega_0_1_2_13_) =l= 0 ;
segment_side_113__hi.. - (1 - omega_0_1_2_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_114__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_14_) =l= 0 ;
segment_side_115__hi.. - (1 - omega_0_1_2_17_)*304.33099565493239 - (0 + y_0_1_ + (-310)) =l= 0 ;
segment_side_116__hi.. 0 + y_0_1_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_17_) =l= 0 ;
segment_side_117__hi.. - (1 - omega_0_1_2_18_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_118__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.1453674137603*omega_0_1_2_18_) =l= 0 ;
segment_side_119__hi.. - (1 - omega_0_1_2_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_120__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_19_) =l= 0 ;
segment_side_121__hi.. - (1 - omega_0_1_2_22_)*594.33099565493239 - (0 + y_0_1_ + (-600)) =l= 0 ;
segment_side_122__hi.. 0 + y_0_1_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_22_) =l= 0 ;
segment_side_123__hi.. - (1 - omega_0_1_2_23_)*217.85143358623969 - (-x_0_1_ + 0 + 70) =l= 0 ;
segment_side_124__hi.. -x_0_1_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_23_) =l= 0 ;
segment_side_125__hi.. - (1 - omega_0_1_2_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_126__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_24_) =l= 0 ;
segment_side_127__hi.. - (1 - omega_0_1_2_27_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_128__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_27_) =l= 0 ;
segment_side_129__hi.. - (1 - omega_0_1_2_28_)*17.851433586239693 - (-x_0_1_ + 0 + 270) =l= 0 ;
segment_side_130__hi.. -x_0_1_ + 0 + 270 - ((-9.9999999999999995e-07) + 58.14536741376031*omega_0_1_2_28_) =l= 0 ;
segment_side_131__hi.. - (1 - omega_0_1_2_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_132__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_29_) =l= 0 ;
segment_side_133__hi.. - (1 - omega_0_1_2_32_)*604.33099565493239 - (0 + y_0_1_ + (-610)) =l= 0 ;
segment_side_134__hi.. 0 + y_0_1_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_32_) =l= 0 ;
segment_side_135__hi.. - (1 - omega_0_1_2_33_)*0 - (-x_0_1_ + 0 + 460) =l= 0 ;
segment_side_136__hi.. -x_0_1_ + 0 + 460 - ((-9.9999999999999995e-07) + 248.1453674137603*omega_0_1_2_33_) =l= 0 ;
segment_side_137__hi.. - (1 - omega_0_1_2_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_138__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_34_) =l= 0 ;
segment_side_139__hi.. - (1 - omega_0_1_2_37_)*584.33099565493239 - (0 + y_0_1_ + (-590)) =l= 0 ;
segment_side_140__hi.. 0 + y_0_1_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_37_) =l= 0 ;
segment_side_141__hi.. - (1 - omega_0_1_2_38_)*0 - (-x_0_1_ + 0 + 650) =l= 0 ;
segment_side_142__hi.. -x_0_1_ + 0 + 650 - ((-9.9999999999999995e-07) + 438.1453674137603*omega_0_1_2_38_) =l= 0 ;
segment_side_143__hi.. - (1 - omega_0_1_2_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_144__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_1_2_39_) =l= 0 ;
segment_side_145__hi.. - (1 - omega_0_2_0_2_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_146__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_2_) =l= 0 ;
segment_side_147__hi.. - (1 - omega_0_2_0_3_)*265.8498335862397 - (-x_0_2_ + 0 + 60) =l= 0 ;
segment_side_148__hi.. -x_0_2_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_3_) =l= 0 ;
segment_side_149__hi.. - (1 - omega_0_2_0_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_150__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_4_) =l= 0 ;
segment_side_151__hi.. - (1 - omega_0_2_0_6_)*226.14376641376032 - (x_0_2_ + 0 + (-400)) =l= 0 ;
segment_side_152__hi.. x_0_2_ + 0 + (-400) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_6_) =l= 0 ;
segment_side_153__hi.. - (1 - omega_0_2_0_7_)*332.3293956549324 - (0 + y_0_2_ + (-300)) =l= 0 ;
segment_side_154__hi.. 0 + y_0_2_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_7_) =l= 0 ;
segment_side_155__hi.. - (1 - omega_0_2_0_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_156__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_9_) =l= 0 ;
segment_side_157__hi.. - (1 - omega_0_2_0_11_)*396.1437664137603 - (x_0_2_ + 0 + (-570)) =l= 0 ;
segment_side_158__hi.. x_0_2_ + 0 + (-570) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_11_) =l= 0 ;
segment_side_159__hi.. - (1 - omega_0_2_0_12_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_160__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_12_) =l= 0 ;
segment_side_161__hi.. - (1 - omega_0_2_0_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_162__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_14_) =l= 0 ;
segment_side_163__hi.. - (1 - omega_0_2_0_16_)*616.1437664137603 - (x_0_2_ + 0 + (-790)) =l= 0 ;
segment_side_164__hi.. x_0_2_ + 0 + (-790) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_16_) =l= 0 ;
segment_side_165__hi.. - (1 - omega_0_2_0_17_)*342.3293956549324 - (0 + y_0_2_ + (-310)) =l= 0 ;
segment_side_166__hi.. 0 + y_0_2_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_17_) =l= 0 ;
segment_side_167__hi.. - (1 - omega_0_2_0_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_168__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_19_) =l= 0 ;
segment_side_169__hi.. - (1 - omega_0_2_0_22_)*632.3293956549323 - (0 + y_0_2_ + (-600)) =l= 0 ;
segment_side_170__hi.. 0 + y_0_2_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_22_) =l= 0 ;
segment_side_171__hi.. - (1 - omega_0_2_0_23_)*255.8498335862397 - (-x_0_2_ + 0 + 70) =l= 0 ;
segment_side_172__hi.. -x_0_2_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_23_) =l= 0 ;
segment_side_173__hi.. - (1 - omega_0_2_0_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_174__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_24_) =l= 0 ;
segment_side_175__hi.. - (1 - omega_0_2_0_26_)*216.14376641376032 - (x_0_2_ + 0 + (-390)) =l= 0 ;
segment_side_176__hi.. x_0_2_ + 0 + (-390) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_26_) =l= 0 ;
segment_side_177__hi.. - (1 - omega_0_2_0_27_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_178__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_27_) =l= 0 ;
segment_side_179__hi.. - (1 - omega_0_2_0_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_180__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_29_) =l= 0 ;
segment_side_181__hi.. - (1 - omega_0_2_0_31_)*386.1437664137603 - (x_0_2_ + 0 + (-560)) =l= 0 ;
segment_side_182__hi.. x_0_2_ + 0 + (-560) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_31_) =l= 0 ;
segment_side_183__hi.. - (1 - omega_0_2_0_32_)*642.3293956549323 - (0 + y_0_2_ + (-610)) =l= 0 ;
segment_side_184__hi.. 0 + y_0_2_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_32_) =l= 0 ;
segment_side_185__hi.. - (1 - omega_0_2_0_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_186__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_34_) =l= 0 ;
segment_side_187__hi.. - (1 - omega_0_2_0_36_)*606.1437664137603 - (x_0_2_ + 0 + (-780)) =l= 0 ;
segment_side_188__hi.. x_0_2_ + 0 + (-780) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_36_) =l= 0 ;
segment_side_189__hi.. - (1 - omega_0_2_0_37_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_190__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_37_) =l= 0 ;
segment_side_191__hi.. - (1 - omega_0_2_0_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_192__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_0_39_) =l= 0 ;
segment_side_193__hi.. - (1 - omega_0_2_1_2_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_194__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_2_) =l= 0 ;
segment_side_195__hi.. - (1 - omega_0_2_1_3_)*265.8498335862397 - (-x_0_2_ + 0 + 60) =l= 0 ;
segment_side_196__hi.. -x_0_2_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_3_) =l= 0 ;
segment_side_197__hi.. - (1 - omega_0_2_1_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_198__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_4_) =l= 0 ;
segment_side_199__hi.. - (1 - omega_0_2_1_7_)*332.3293956549324 - (0 + y_0_2_ + (-300)) =l= 0 ;
segment_side_200__hi.. 0 + y_0_2_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_7_) =l= 0 ;
segment_side_201__hi.. - (1 - omega_0_2_1_8_)*65.84983358623969 - (-x_0_2_ + 0 + 260) =l= 0 ;
segment_side_202__hi.. -x_0_2_ + 0 + 260 - ((-9.9999999999999995e-07) + 86.14376741376031*omega_0_2_1_8_) =l= 0 ;
segment_side_203__hi.. - (1 - omega_0_2_1_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_204__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_9_) =l= 0 ;
segment_side_205__hi.. - (1 - omega_0_2_1_12_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_206__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_12_) =l= 0 ;
segment_side_207__hi.. - (1 - omega_0_2_1_13_)*0 - (-x_0_2_ + 0 + 470) =l= 0 ;
segment_side_208__hi.. -x_0_2_ + 0 + 470 - ((-9.9999999999999995e-07) + 296.1437674137603*omega_0_2_1_13_) =l= 0 ;
segment_side_209__hi.. - (1 - omega_0_2_1_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_210__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_14_) =l= 0 ;
segment_side_211__hi.. - (1 - omega_0_2_1_17_)*342.3293956549324 - (0 + y_0_2_ + (-310)) =l= 0 ;
segment_side_212__hi.. 0 + y_0_2_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_17_) =l= 0 ;
segment_side_213__hi.. - (1 - omega_0_2_1_18_)*0 - (-x_0_2_ + 0 + 650) =l= 0 ;
segment_side_214__hi.. -x_0_2_ + 0 + 650 - ((-9.9999999999999995e-07) + 476.1437674137603*omega_0_2_1_18_) =l= 0 ;
segment_side_215__hi.. - (1 - omega_0_2_1_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_216__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_19_) =l= 0 ;
segment_side_217__hi.. - (1 - omega_0_2_1_22_)*632.3293956549323 - (0 + y_0_2_ + (-600)) =l= 0 ;
segment_side_218__hi.. 0 + y_0_2_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_22_) =l= 0 ;
segment_side_219__hi.. - (1 - omega_0_2_1_23_)*255.8498335862397 - (-x_0_2_ + 0 + 70) =l= 0 ;
segment_side_220__hi.. -x_0_2_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_23_) =l= 0 ;
segment_side_221__hi.. - (1 - omega_0_2_1_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_222__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_24_) =l= 0 ;
segment_side_223__hi.. - (1 - omega_0_2_1_27_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_224__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_27_) =l= 0 ;
segment_side_225__hi.. - (1 - omega_0_2_1_28_)*55.849833586239697 - (-x_0_2_ + 0 + 270) =l= 0 ;
segment_side_226__hi.. -x_0_2_ + 0 + 270 - ((-9.9999999999999995e-07) + 96.14376741376031*omega_0_2_1_28_) =l= 0 ;
segment_side_227__hi.. - (1 - omega_0_2_1_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_228__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_29_) =l= 0 ;
segment_side_229__hi.. - (1 - omega_0_2_1_32_)*642.3293956549323 - (0 + y_0_2_ + (-610)) =l= 0 ;
segment_side_230__hi.. 0 + y_0_2_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_32_) =l= 0 ;
segment_side_231__hi.. - (1 - omega_0_2_1_33_)*0 - (-x_0_2_ + 0 + 460) =l= 0 ;
segment_side_232__hi.. -x_0_2_ + 0 + 460 - ((-9.9999999999999995e-07) + 286.1437674137603*omega_0_2_1_33_) =l= 0 ;
segment_side_233__hi.. - (1 - omega_0_2_1_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_234__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_34_) =l= 0 ;
segment_side_235__hi.. - (1 - omega_0_2_1_37_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_236__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_37_) =l= 0 ;
segment_side_237__hi.. - (1 - omega_0_2_1_38_)*0 - (-x_0_2_ + 0 + 650) =l= 0 ;
segment_side_238__hi.. -x_0_2_ + 0 + 650 - ((-9.9999999999999995e-07) + 476.1437674137603*omega_0_2_1_38_) =l= 0 ;
segment_side_239__hi.. - (1 - omega_0_2_1_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_240__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_1_39_) =l= 0 ;
segment_side_241__hi.. - (1 - omega_0_2_2_2_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_242__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_2_) =l= 0 ;
segment_side_243__hi.. - (1 - omega_0_2_2_3_)*265.8498335862397 - (-x_0_2_ + 0 + 60) =l= 0 ;
segment_side_244__hi.. -x_0_2_ + 0 + 60 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_3_) =l= 0 ;
segment_side_245__hi.. - (1 - omega_0_2_2_4_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_246__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_4_) =l= 0 ;
segment_side_247__hi.. - (1 - omega_0_2_2_7_)*332.3293956549324 - (0 + y_0_2_ + (-300)) =l= 0 ;
segment_side_248__hi.. 0 + y_0_2_ + (-300) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_7_) =l= 0 ;
segment_side_249__hi.. - (1 - omega_0_2_2_8_)*65.84983358623969 - (-x_0_2_ + 0 + 260) =l= 0 ;
segment_side_250__hi.. -x_0_2_ + 0 + 260 - ((-9.9999999999999995e-07) + 86.14376741376031*omega_0_2_2_8_) =l= 0 ;
segment_side_251__hi.. - (1 - omega_0_2_2_9_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_252__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_9_) =l= 0 ;
segment_side_253__hi.. - (1 - omega_0_2_2_12_)*322.3293956549324 - (0 + y_0_2_ + (-290)) =l= 0 ;
segment_side_254__hi.. 0 + y_0_2_ + (-290) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_12_) =l= 0 ;
segment_side_255__hi.. - (1 - omega_0_2_2_13_)*0 - (-x_0_2_ + 0 + 470) =l= 0 ;
segment_side_256__hi.. -x_0_2_ + 0 + 470 - ((-9.9999999999999995e-07) + 296.1437674137603*omega_0_2_2_13_) =l= 0 ;
segment_side_257__hi.. - (1 - omega_0_2_2_14_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_258__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_14_) =l= 0 ;
segment_side_259__hi.. - (1 - omega_0_2_2_17_)*342.3293956549324 - (0 + y_0_2_ + (-310)) =l= 0 ;
segment_side_260__hi.. 0 + y_0_2_ + (-310) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_17_) =l= 0 ;
segment_side_261__hi.. - (1 - omega_0_2_2_18_)*0 - (-x_0_2_ + 0 + 650) =l= 0 ;
segment_side_262__hi.. -x_0_2_ + 0 + 650 - ((-9.9999999999999995e-07) + 476.1437674137603*omega_0_2_2_18_) =l= 0 ;
segment_side_263__hi.. - (1 - omega_0_2_2_19_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_264__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_19_) =l= 0 ;
segment_side_265__hi.. - (1 - omega_0_2_2_22_)*632.3293956549323 - (0 + y_0_2_ + (-600)) =l= 0 ;
segment_side_266__hi.. 0 + y_0_2_ + (-600) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_22_) =l= 0 ;
segment_side_267__hi.. - (1 - omega_0_2_2_23_)*255.8498335862397 - (-x_0_2_ + 0 + 70) =l= 0 ;
segment_side_268__hi.. -x_0_2_ + 0 + 70 - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_23_) =l= 0 ;
segment_side_269__hi.. - (1 - omega_0_2_2_24_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_270__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_24_) =l= 0 ;
segment_side_271__hi.. - (1 - omega_0_2_2_27_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_272__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_27_) =l= 0 ;
segment_side_273__hi.. - (1 - omega_0_2_2_28_)*55.849833586239697 - (-x_0_2_ + 0 + 270) =l= 0 ;
segment_side_274__hi.. -x_0_2_ + 0 + 270 - ((-9.9999999999999995e-07) + 96.14376741376031*omega_0_2_2_28_) =l= 0 ;
segment_side_275__hi.. - (1 - omega_0_2_2_29_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_276__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_29_) =l= 0 ;
segment_side_277__hi.. - (1 - omega_0_2_2_32_)*642.3293956549323 - (0 + y_0_2_ + (-610)) =l= 0 ;
segment_side_278__hi.. 0 + y_0_2_ + (-610) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_32_) =l= 0 ;
segment_side_279__hi.. - (1 - omega_0_2_2_33_)*0 - (-x_0_2_ + 0 + 460) =l= 0 ;
segment_side_280__hi.. -x_0_2_ + 0 + 460 - ((-9.9999999999999995e-07) + 286.1437674137603*omega_0_2_2_33_) =l= 0 ;
segment_side_281__hi.. - (1 - omega_0_2_2_34_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_282__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_34_) =l= 0 ;
segment_side_283__hi.. - (1 - omega_0_2_2_37_)*622.3293956549323 - (0 + y_0_2_ + (-590)) =l= 0 ;
segment_side_284__hi.. 0 + y_0_2_ + (-590) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_37_) =l= 0 ;
segment_side_285__hi.. - (1 - omega_0_2_2_38_)*0 - (-x_0_2_ + 0 + 650) =l= 0 ;
segment_side_286__hi.. -x_0_2_ + 0 + 650 - ((-9.9999999999999995e-07) + 476.1437674137603*omega_0_2_2_38_) =l= 0 ;
segment_side_287__hi.. - (1 - omega_0_2_2_39_)*50 - (0 + 0 + 100 + (-150)) =l= 0 ;
segment_side_288__hi.. 0 + 0 + 100 + (-150) - ((-9.9999999999999995e-07) + 9.9999999999999995e-07*omega_0_2_2_39_) =l= 0 ;
c10_select_1__hi.. counts_0_1_0_ - psi_0_1_0_ =l= 0 ;
c10_select_2__hi.. counts_0_1_0_ + (-1) =l= 0 ;
c10_select_3__hi.. counts_0_1_1_ - psi_0_1_1_ =l= 0 ;
c10_select_4__hi.. counts_0_1_1_ + (-1) =l= 0 ;
c10_select_5__hi.. counts_0_1_2_ - psi_0_1_2_ =l= 0 ;
c10_select_6__hi.. counts_0_1_2_ + (-1) =l= 0 ;
c10_select_7__hi.. counts_0_2_0_ - psi_0_2_0_ =l= 0 ;
c10_select_8__hi.. counts_0_2_0_ + (-1) =l= 0 ;
c10_select_9__hi.. counts_0_2_1_ - psi_0_2_1_ =l= 0 ;
c10_select_10__hi.. counts_0_2_1_ + (-1) =l= 0 ;
c10_select_11__hi.. counts_0_2_2_ - psi_0_2_2_ =l= 0 ;
c10_select_12__hi.. counts_0_2_2_ + (-1) =l= 0 ;
c13_predict_0_1_0_0_.. Sm_0_1_0_0_ =e= 8.190213484179443 ;
c13_predict_0_1_0_1_.. Sm_0_1_0_1_ =e= -3.5793913910529449 ;
c13_predict_0_1_0_2_.. Sm_0_1_0_2_ =e= 4.872497057374348 ;
c13_predict_0_1_0_3_.. Sm_0_1_0_3_ =e= -1.5742782083225786 ;
c13_predict_0_1_1_1_.. Sm_0_1_1_1_ =e= 4.3525510230571856 ;
c13_predict_0_1_1_2_.. Sm_0_1_1_2_ =e= -1.4849286969196256 ;
c13_predict_0_1_1_3_.. Sm_0_1_1_3_ =e= 2.7903945615425849 ;
c13_predict_0_1_2_2_.. Sm_0_1_2_2_ =e= 3.8357676387671789 ;
c13_predict_0_1_2_3_.. Sm_0_1_2_3_ =e= -0.5286136437739104 ;
c13_predict_0_1_3_3_.. Sm_0_1_3_3_ =e= 2.4732661425131863 ;
c13_predict_0_2_0_0_.. Sm_0_2_0_0_ - (Sp_0_1_0_0_ + Sp_0_1_0_2_ + Sp_0_1_0_2_ + Sp_0_1_2_2_ + 0.3333333333333333) =e= 0 ;
c13_predict_0_2_0_1_.. Sm_0_2_0_1_ - (Sp_0_1_0_1_ + Sp_0_1_0_3_ + Sp_0_1_1_2_ + Sp_0_1_2_3_) =e= 0 ;
c13_predict_0_2_0_2_.. Sm_0_2_0_2_ - (Sp_0_1_0_2_ + Sp_0_1_2_2_ + 0.5) =e= 0 ;
c13_predict_0_2_0_3_.. Sm_0_2_0_3_ - (Sp_0_1_0_3_ + Sp_0_1_2_3_) =e= 0 ;
c13_predict_0_2_1_1_.. Sm_0_2_1_1_ - (Sp_0_1_1_1_ + Sp_0_1_1_3_ + Sp_0_1_1_3_ + Sp_0_1_3_3_ + 0.3333333333333333) =e= 0 ;
c13_predict_0_2_1_2_.. Sm_0_2_1_2_ - (Sp_0_1_1_2_ + Sp_0_1_2_3_) =e= 0 ;
c13_predict_0_2_1_3_.. Sm_0_2_1_3_ - (Sp_0_1_1_3_ + Sp_0_1_3_3_ + 0.5) =e= 0 ;
c13_predict_0_2_2_2_.. Sm_0_2_2_2_ - (Sp_0_1_2_2_ + 1) =e= 0 ;
c13_predict_0_2_2_3_.. Sm_0_2_2_3_ - Sp_0_1_2_3_ =e= 0 ;
c13_predict_0_2_3_3_.. Sm_0_2_3_3_ - (Sp_0_1_3_3_ + 1) =e= 0 ;
c13_predict_1_1_0_0_.. Sm_1_1_0_0_ =e= 90.24772855839579 ;
c13_predict_1_1_0_1_.. Sm_1_1_0_1_ =e= -7.9426105586570168 ;
c13_predict_1_1_0_2_.. Sm_1_1_0_2_ =e= 22.77872131607926 ;
c13_predict_1_1_0_3_.. Sm_1_1_0_3_ =e= -1.4010492510269976 ;
c13_predict_1_1_1_1_.. Sm_1_1_1_1_ =e= 198.95479129822743 ;
c13_predict_1_1_1_2_.. Sm_1_1_1_2_ =e= -1.543831784558795 ;
c13_predict_1_1_1_3_.. Sm_1_1_1_3_ =e= 47.361322158506148 ;
c13_predict_1_1_2_2_.. Sm_1_1_2_2_ =e= 8.411906177025279 ;
c13_predict_1_1_2_3_.. Sm_1_1_2_3_ =e= -0.27476236282465405 ;
c13_predict_1_1_3_3_.. Sm_1_1_3_3_ =e= 16.56518648918098 ;
c13_predict_1_2_0_0_.. Sm_1_2_0_0_ - (Sp_1_1_0_0_ + Sp_1_1_0_2_ + Sp_1_1_0_2_ + Sp_1_1_2_2_ + 0.3333333333333333) =e= 0 ;
c13_predict_1_2_0_1_.. Sm_1_2_0_1_ - (Sp_1_1_0_1_ + Sp_1_1_0_3_ + Sp_1_1_1_2_ + Sp_1_1_2_3_) =e= 0 ;
c13_predict_1_2_0_2_.. Sm_1_2_0_2_ - (Sp_1_1_0_2_ + Sp_1_1_2_2_ + 0.5) =e= 0 ;
c13_predict_1_2_0_3_.. Sm_1_2_0_3_ - (Sp_1_1_0_3_ + Sp_1_1_2_3_) =e= 0 ;
c13_predict_1_2_1_1_.. Sm_1_2_1_1_ - (Sp_1_1_1_1_ + Sp_1_1_1_3_ + Sp_1_1_1_3_ + Sp_1_1_3_3_ + 0.3333333333333333) =e= 0 ;
c13_predict_1_2_1_2_.. Sm_1_2_1_2_ - (Sp_1_1_1_2_ + Sp_1_1_2_3_) =e= 0 ;
c13_predict_1_2_1_3_.. Sm_1_2_1_3_ - (Sp_1_1_1_3_ + Sp_1_1_3_3_ + 0.5) =e= 0 ;
c13_predict_1_2_2_2_.. Sm_1_2_2_2_ - (Sp_1_1_2_2_ + 1) =e= 0 ;
c13_predict_1_2_2_3_.. Sm_1_2_2_3_ - Sp_1_1_2_3_ =e= 0 ;
c13_predict_1_2_3_3_.. Sm_1_2_3_3_ - (Sp_1_1_3_3_ + 1) =e= 0 ;
c13_predict_2_1_0_0_.. Sm_2_1_0_0_ =e= 89.0003642798521 ;
c13_predict_2_1_0_1_.. Sm_2_1_0_1_ =e= -4.637870430396372 ;
c13_predict_2_1_0_2_.. Sm_2_1_0_2_ =e= 22.517012018033455 ;
c13_predict_2_1_0_3_.. Sm_2_1_0_3_ =e= -0.828340064645475 ;
c13_predict_2_1_1_1_.. Sm_2_1_1_1_ =e= 186.78437550761154 ;
c13_predict_2_1_1_2_.. Sm_2_1_1_2_ =e= -0.91229725274315876 ;
c13_predict_2_1_1_3_.. Sm_2_1_1_3_ =e= 45.51290562925335 ;
c13_predict_2_1_2_2_.. Sm_2_1_2_2_ =e= 8.344796732068623 ;
c13_predict_2_1_2_3_.. Sm_2_1_2_3_ =e= -0.2297016872796851 ;
c13_predict_2_1_3_3_.. Sm_2_1_3_3_ =e= 16.607148460227069 ;
c13_predict_2_2_0_0_.. Sm_2_2_0_0_ - (Sp_2_1_0_0_ + Sp_2_1_0_2_ + Sp_2_1_0_2_ + Sp_2_1_2_2_ + 0.3333333333333333) =e= 0 ;
c13_predict_2_2_0_1_.. Sm_2_2_0_1_ - (Sp_2_1_0_1_ + Sp_2_1_0_3_ + Sp_2_1_1_2_ + Sp_2_1_2_3_) =e= 0 ;
c13_predict_2_2_0_2_.. Sm_2_2_0_2_ - (Sp_2_1_0_2_ + Sp_2_1_2_2_ + 0.5) =e= 0 ;
c13_predict_2_2_0_3_.. Sm_2_2_0_3_ - (Sp_2_1_0_3_ + Sp_2_1_2_3_) =e= 0 ;
c13_predict_2_2_1_1_.. Sm_2_2_1_1_ - (Sp_2_1_1_1_ + Sp_2_1_1_3_ + Sp_2_1_1_3_ + Sp_2_1_3_3_ + 0.3333333333333333) =e= 0 ;
c13_predict_2_2_1_2_.. Sm_2_2_1_2_ - (Sp_2_1_1_2_ + Sp_2_1_2_3_) =e= 0 ;
c13_predict_2_2_1_3_.. Sm_2_2_1_3_ - (Sp_2_1_1_3_ + Sp_2_1_3_3_ + 0.5) =e= 0 ;
c13_predict_2_2_2_2_.. Sm_2_2_2_2_ - (Sp_2_1_2_2_ + 1) =e= 0 ;
c13_predict_2_2_2_3_.. Sm_2_2_2_3_ - Sp_2_1_2_3_ =e= 0 ;
c13_predict_2_2_3_3_.. Sm_2_2_3_3_ - (Sp_2_1_3_3_ + 1) =e= 0 ;
c13_prior_inverse_0_1_0_0_.. Sm_0_1_0_0_*Ym_0_1_0_0_ + Sm_0_1_0_1_*Ym_0_1_0_1_ + Sm_0_1_0_2_*Ym_0_1_0_2_ + Sm_0_1_0_3_*Ym_0_1_0_3_ =e= 1 ;
c13_prior_inverse_0_1_0_1_.. Sm_0_1_0_0_*Ym_0_1_0_1_ + Sm_0_1_0_1_*Ym_0_1_1_1_ + Sm_0_1_0_2_*Ym_0_1_1_2_ + Sm_0_1_0_3_*Ym_0_1_1_3_ =e= 0 ;
c13_prior_inverse_0_1_0_2_.. Sm_0_1_0_0_*Ym_0_1_0_2_ + Sm_0_1_0_1_*Ym_0_1_1_2_ + Sm_0_1_0_2_*Ym_0_1_2_2_ + Sm_0_1_0_3_*Ym_0_1_2_3_ =e= 0 ;
c13_prior_inverse_0_1_0_3_.. Sm_0_1_0_0_*Ym_0_1_0_3_ + Sm_0_1_0_1_*Ym_0_1_1_3_ + Sm_0_1_0_2_*Ym_0_1_2_3_ + Sm_0_1_0_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_1_1_.. Sm_0_1_0_1_*Ym_0_1_0_1_ + Sm_0_1_1_1_*Ym_0_1_1_1_ + Sm_0_1_1_2_*Ym_0_1_1_2_ + Sm_0_1_1_3_*Ym_0_1_1_3_ =e= 1 ;
c13_prior_inverse_0_1_1_2_.. Sm_0_1_0_1_*Ym_0_1_0_2_ + Sm_0_1_1_1_*Ym_0_1_1_2_ + Sm_0_1_1_2_*Ym_0_1_2_2_ + Sm_0_1_1_3_*Ym_0_1_2_3_ =e= 0 ;
c13_prior_inverse_0_1_1_3_.. Sm_0_1_0_1_*Ym_0_1_0_3_ + Sm_0_1_1_1_*Ym_0_1_1_3_ + Sm_0_1_1_2_*Ym_0_1_2_3_ + Sm_0_1_1_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_2_2_.. Sm_0_1_0_2_*Ym_0_1_0_2_ + Sm_0_1_1_2_*Ym_0_1_1_2_ + Sm_0_1_2_2_*Ym_0_1_2_2_ + Sm_0_1_2_3_*Ym_0_1_2_3_ =e= 1 ;
c13_prior_inverse_0_1_2_3_.. Sm_0_1_0_2_*Ym_0_1_0_3_ + Sm_0_1_1_2_*Ym_0_1_1_3_ + Sm_0_1_2_2_*Ym_0_1_2_3_ + Sm_0_1_2_3_*Ym_0_1_3_3_ =e= 0 ;
c13_prior_inverse_0_1_3_3_.. Sm_0_1_0_3_*Ym_0_1_0_3_ + Sm_0_1_1_3_*Ym_0_1_1_3_ + Sm_0_1_2_3_*Ym_0_1_2_3_ + Sm_0_1_3_3_*Ym_0_1_3_3_ =e= 1 ;
c13_prior_inverse_0_2_0_0_.. Sm_0_2_0_0_*Ym_0_2_0_0_ + Sm_0_2_0_1_*Ym_0_2_0_1_ + Sm_0_2_0_2_*Ym_0_2_0_2_ + Sm_0_2_0_3_*Ym_0_2_0_3_ =e= 1 ;
c13_prior_inverse_0_2_0_1_.. Sm_0_2_0_0_*Ym_0_2_0_1_ + Sm_0_2_0_1_*Ym_0_2_1_1_ + Sm_0_2_0_2_*Ym_0_2_1_2_ + Sm_0_2_0_3_*Ym_0_2_1_3_ =e= 0 ;
c13_prior_inverse_0_2_0_2_.. Sm_0_2_0_0_*Ym_0_2_0_2_ + Sm_0_2_0_1_*Ym_0_2_1_2_ + Sm_0_2_0_2_*Ym_0_2_2_2_ + Sm_0_2_0_3_*Ym_0_2_2_3_ =e= 0 ;
c13_prior_inverse_0_2_0_3_.. Sm_0_2_0_0_*Ym_0_2_0_3_ + Sm_0_2_0_1_*Ym_0_2_1_3_ + Sm_0_2_0_2_*Ym_0_2_2_3_ + Sm_0_2_0_3_*Ym_0_2_3_3_ =e= 0 ;
c13_prior_inverse_0_2_1_1_.. Sm_0_2_0_1_*Ym_0_2_0_1_ + Sm_0_2_1_1_*Ym_0_2_1_1_ + Sm_0_2_1_2_*Ym_0_2_1_2_ + Sm_0_2_1_3_*Ym_0_2_1_3_ =e= 1 ;
c13_prior_inverse_0_2_1_2_.. Sm_0_2_0_1_*Ym_0_2_0_2_ + Sm_0_2_1_1_*Ym_0_2_1_2_ + Sm_0_2_1_2_*Ym_0_2_2_2_ + Sm_0_2_1_3_*Ym_0_2_2_3_ =e= 0 ;
c13_prior_inverse_0_2_1_3_.. Sm_0_2_0_1_*Ym_0_2_0_3_ + Sm_0_2_1_1_*Ym_0_2_1_3_ + Sm_0_2_1_2_*Ym_0_2_2_3_ + Sm_0_2_1_3_*Ym_0_2_3_3_ =e= 0 ;
c13_prior_inverse_0_2_2_2_.. Sm_0_2_0_2_*Ym_0_2_0_2_ + Sm_0_2_1_2_*Ym_0_2_1_2_ + Sm_0_2_2_2_*Ym_0_2_2_2_ + Sm_0_2_2_3_*Ym_0_2_2_3_ =e= 1 ;
c13_prior_inverse_0_2_2_3_.. Sm_0_2_0_2_*Ym_0_2_0_3_ + Sm_0_2_1_2_*Ym_0_2_1_3_ + Sm_0_2_2_2_*Ym_0_2_2_3_ + Sm_0_2_2_3_*Ym_0_2_3_3_ =e= 0 ;
c13_prior_inverse_0_2_3_3_.. Sm_0_2_0_3_*Ym_0_2_0_3_ + Sm_0_2_1_3_*Ym_0_2_1_3_ + Sm_0_2_2_3_*Ym_0_2_2_3_ + Sm_0_2_3_3_*Ym_0_2_3_3_ =e= 1 ;
c13_prior_inverse_1_1_0_0_.. Sm_1_1_0_0_*Ym_1_1_0_0_ + Sm_1_1_0_1_*Ym_1_1_0_1_ + Sm_1_1_0_2_*Ym_1_1_0_2_ + Sm_1_1_0_3_*Ym_1_1_0_3_ =e= 1 ;
c13_prior_inverse_1_1_0_1_.. Sm_1_1_0_0_*Ym_1_1_0_1_ + Sm_1_1_0_1_*Ym_1_1_1_1_ + Sm_1_1_0_2_*Ym_1_1_1_2_ + Sm_1_1_0_3_*Ym_1_1_1_3_ =e= 0 ;
c13_prior_inverse_1_1_0_2_.. Sm_1_1_0_0_*Ym_1_1_0_2_ + Sm_1_1_0_1_*Ym_1_1_1_2_ + Sm_1_1_0_2_*Ym_1_1_2_2_ + Sm_1_1_0_3_*Ym_1_1_2_3_ =e= 0 ;
c13_prior_inverse_1_1_0_3_.. Sm_1_1_0_0_*Ym_1_1_0_3_ + Sm_1_1_0_1_*Ym_1_1_1_3_ + Sm_1_1_0_2_*Ym_1_1_2_3_ + Sm_1_1_0_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_1_1_.. Sm_1_1_0_1_*Ym_1_1_0_1_ + Sm_1_1_1_1_*Ym_1_1_1_1_ + Sm_1_1_1_2_*Ym_1_1_1_2_ + Sm_1_1_1_3_*Ym_1_1_1_3_ =e= 1 ;
c13_prior_inverse_1_1_1_2_.. Sm_1_1_0_1_*Ym_1_1_0_2_ + Sm_1_1_1_1_*Ym_1_1_1_2_ + Sm_1_1_1_2_*Ym_1_1_2_2_ + Sm_1_1_1_3_*Ym_1_1_2_3_ =e= 0 ;
c13_prior_inverse_1_1_1_3_.. Sm_1_1_0_1_*Ym_1_1_0_3_ + Sm_1_1_1_1_*Ym_1_1_1_3_ + Sm_1_1_1_2_*Ym_1_1_2_3_ + Sm_1_1_1_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_2_2_.. Sm_1_1_0_2_*Ym_1_1_0_2_ + Sm_1_1_1_2_*Ym_1_1_1_2_ + Sm_1_1_2_2_*Ym_1_1_2_2_ + Sm_1_1_2_3_*Ym_1_1_2_3_ =e= 1 ;
c13_prior_inverse_1_1_2_3_.. Sm_1_1_0_2_*Ym_1_1_0_3_ + Sm_1_1_1_2_*Ym_1_1_1_3_ + Sm_1_1_2_2_*Ym_1_1_2_3_ + Sm_1_1_2_3_*Ym_1_1_3_3_ =e= 0 ;
c13_prior_inverse_1_1_3_3_.. Sm_1_1_0_3_*Ym_1_1_0_3_ + Sm_1_1_1_3_*Ym_1_1_1_3_ + Sm_1_1_2_3_*Ym_1_1_2_3_ + Sm_1_1_3_3_*Ym_1_1_3_3_ =e= 1 ;
c13_prior_inverse_1_2_0_0_.. Sm_1_2_0_0_*Ym_1_2_0_0_ + Sm_1_2_0_1_*Ym_1_2_0_1_ + Sm_1_2_0_2_*Ym_1_2_0_2_ + Sm_1_2_0_3_*Ym_1_2_0_3_ =e= 1 ;
c13_prior_inverse_1_2_0_1_.. Sm_1_2_0_0_*Ym_1_2_0_1_ + Sm_1_2_0_1_*Ym_1_2_1_1_ + Sm_1_2_0_2_*Ym_1_2_1_2_ + Sm_1_2_0_3_*Ym_1_2_1_3_ =e= 0 ;
c13_prior_inverse_1_2_0_2_.. Sm_1_2_0_0_*Ym_1_2_0_2_ + Sm_1_2_0_1_*Ym_1_2_1_2_ + Sm_1_2_0_2_*Ym_1_2_2_2_ + Sm_1_2_0_3_*Ym_1_2_2_3_ =e= 0 ;
c13_prior_inverse_1_2_0_3_.. Sm_1_2_0_0_*Ym_1_2_0_3_ + Sm_1_2_0_1_*Ym_1_2_1_3_ + Sm_1_2_0_2_*Ym_1_2_2_3_ + Sm_1_2_0_3_*Ym_1_2_3_3_ =e= 0 ;
c13_prior_inverse_1_2_1_1_.. Sm_1_2_0_1_*Ym_1_2_0_1_ + Sm_1_2_1_1_*Ym_1_2_1_1_ + Sm_1_2_1_2_*Ym_1_2_1_2_ + Sm_1_2_1_3_*Ym_1_2_1_3_ =e= 1 ;
c13_prior_inverse_1_2_1_2_.. Sm_1_2_0_1_*Ym_1_2_0_2_ + Sm_1_2_1_1_*Ym_1_2_1_2_ + Sm_1_2_1_2_*Ym_1_2_2_2_ + Sm_1_2_1_3_*Ym_1_2_2_3_ =e= 0 ;
c13_prior_inverse_1_2_1_3_.. Sm_1_2_0_1_*Ym_1_2_0_3_ + Sm_1_2_1_1_*Ym_1_2_1_3_ + Sm_1_2_1_2_*Ym_1_2_2_3_ + Sm_1_2_1_3_*Ym_1_2_3_3_ =e= 0 ;
c13_prior_inverse_1_2_2_2_.. Sm_1_2_0_2_*Ym_1_2_0_2_ + Sm_1_2_1_2_*Ym_1_2_1_2_ + Sm_1_2_2_2_*Ym_1_2_2_2_ + Sm_1_2_2_3_*Ym_1_2_2_3_ =e= 1 ;
c13_prior_inverse_1_2_2_3_.. Sm_1_2_0_2_*Ym_1_2_0_3_ + Sm_1_2_1_2_*Ym_1_2_1_3_ + Sm_1_2_2_2_*Ym_1_2_2_3_ + Sm_1_2_2_3_*Ym_1_2_3_3_ =e= 0 ;
c13_prior_inverse_1_2_3_3_.. Sm_1_2_0_3_*Ym_1_2_0_3_ + Sm_1_2_1_3_*Ym_1_2_1_3_ + Sm_1_2_2_3_*Ym_1_2_2_3_ + Sm_1_2_3_3_*Ym_1_2_3_3_ =e= 1 ;
c13_prior_inverse_2_1_0_0_.. Sm_2_1_0_0_*Ym_2_1_0_0_ + Sm_2_1_0_1_*Ym_2_1_0_1_ + Sm_2_1_0_2_*Ym_2_1_0_2_ + Sm_2_1_0_3_*Ym_2_1_0_3_ =e= 1 ;
c13_prior_inverse_2_1_0_1_.. Sm_2_1_0_0_*Ym_2_1_0_1_ + Sm_2_1_0_1_*Ym_2_1_1_1_ + Sm_2_1_0_2_*Ym_2_1_1_2_ + Sm_2_1_0_3_*Ym_2_1_1_3_ =e= 0 ;
c13_prior_inverse_2_1_0_2_.. Sm_2_1_0_0_*Ym_2_1_0_2_ + Sm_2_1_0_1_*Ym_2_1_1_2_ + Sm_2_1_0_2_*Ym_2_1_2_2_ + Sm_2_1_0_3_*Ym_2_1_2_3_ =e= 0 ;
c13_prior_inverse_2_1_0_3_.. Sm_2_1_0_0_*Ym_2_1_0_3_ + Sm_2_1_0_1_*Ym_2_1_1_3_ + Sm_2_1_0_2_*Ym_2_1_2_3_ + Sm_2_1_0_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_1_1_.. Sm_2_1_0_1_*Ym_2_1_0_1_ + Sm_2_1_1_1_*Ym_2_1_1_1_ + Sm_2_1_1_2_*Ym_2_1_1_2_ + Sm_2_1_1_3_*Ym_2_1_1_3_ =e= 1 ;
c13_prior_inverse_2_1_1_2_.. Sm_2_1_0_1_*Ym_2_1_0_2_ + Sm_2_1_1_1_*Ym_2_1_1_2_ + Sm_2_1_1_2_*Ym_2_1_2_2_ + Sm_2_1_1_3_*Ym_2_1_2_3_ =e= 0 ;
c13_prior_inverse_2_1_1_3_.. Sm_2_1_0_1_*Ym_2_1_0_3_ + Sm_2_1_1_1_*Ym_2_1_1_3_ + Sm_2_1_1_2_*Ym_2_1_2_3_ + Sm_2_1_1_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_2_2_.. Sm_2_1_0_2_*Ym_2_1_0_2_ + Sm_2_1_1_2_*Ym_2_1_1_2_ + Sm_2_1_2_2_*Ym_2_1_2_2_ + Sm_2_1_2_3_*Ym_2_1_2_3_ =e= 1 ;
c13_prior_inverse_2_1_2_3_.. Sm_2_1_0_2_*Ym_2_1_0_3_ + Sm_2_1_1_2_*Ym_2_1_1_3_ + Sm_2_1_2_2_*Ym_2_1_2_3_ + Sm_2_1_2_3_*Ym_2_1_3_3_ =e= 0 ;
c13_prior_inverse_2_1_3_3_.. Sm_2_1_0_3_*Ym_2_1_0_3_ + Sm_2_1_1_3_*Ym_2_1_1_3_ + Sm_2_1_2_3_*Ym_2_1_2_3_ + Sm_2_1_3_3_*Ym_2_1_3_3_ =e= 1 ;
c13_prior_inverse_2_2_0_0_.. Sm_2_2_0_0_*Ym_2_2_0_0_ + Sm_2_2_0_1_*Ym_2_2_0_1_ + Sm_2_2_0_2_*Ym_2_2_0_2_ + Sm_2_2_0_3_*Ym_2_2_0_3_ =e= 1 ;
c13_prior_inverse_2_2_0_1_.. Sm_2_2_0_0_*Ym_2_2_0_1_ + Sm_2_2_0_1_*Ym_2_2_1_1_ + Sm_2_2_0_2_*Ym_2_2_1_2_ + Sm_2_2_0_3_*Ym_2_2_1_3_ =e= 0 ;
c13_prior_inverse_2_2_0_2_.. Sm_2_2_0_0_*Ym_2_2_0_2_ + Sm_2_2_0_1_*Ym_2_2_1_2_ + Sm_2_2_0_2_*Ym_2_2_2_2_ + Sm_2_2_0_3_*Ym_2_2_2_3_ =e= 0 ;
c13_prior_inverse_2_2_0_3_.. Sm_2_2_0_0_*Ym_2_2_0_3_ + Sm_2_2_0_1_*Ym_2_2_1_3_ + Sm_2_2_0_2_*Ym_2_2_2_3_ + Sm_2_2_0_3_*Ym_2_2_3_3_ =e= 0 ;
c13_prior_inverse_2_2_1_1_.. Sm_2_2_0_1_*Ym_2_2_0_1_ + Sm_2_2_1_1_*Ym_2_2_1_1_ + Sm_2_2_1_2_*Ym_2_2_1_2_ + Sm_2_2_1_3_*Ym_2_2_1_3_ =e= 1 ;
c13_prior_inverse_2_2_1_2_.. Sm_2_2_0_1_*Ym_2_2_0_2_ + Sm_2_2_1_1_*Ym_2_2_1_2_ + Sm_2_2_1_2_*Ym_2_2_2_2_ + Sm_2_2_1_3_*Ym_2_2_2_3_ =e= 0 ;
c13_prior_inverse_2_2_1_3_.. Sm_2_2_0_1_*Ym_2_2_0_3_ + Sm_2_2_1_1_*Ym_2_2_1_3_ + Sm_2_2_1_2_*Ym_2_2_2_3_ + Sm_2_2_1_3_*Ym_2_2_3_3_ =e= 0 ;
c13_prior_inverse_2_2_2_2_.. Sm_2_2_0_2_*Ym_2_2_0_2_ + Sm_2_2_1_2_*Ym_2_2_1_2_ + Sm_2_2_2_2_*Ym_2_2_2_2_ + Sm_2_2_2_3_*Ym_2_2_2_3_ =e= 1 ;
c13_prior_inverse_2_2_2_3_.. Sm_2_2_0_2_*Ym_2_2_0_3_ + Sm_2_2_1_2_*Ym_2_2_1_3_ + Sm_2_2_2_2_*Ym_2_2_2_3_ + Sm_2_2_2_3_*Ym_2_2_3_3_ =e= 0 ;
c13_prior_inverse_2_2_3_3_.. Sm_2_2_0_3_*Ym_2_2_0_3_ + Sm_2_2_1_3_*Ym_2_2_1_3_ + Sm_2_2_2_3_*Ym_2_2_2_3_ + Sm_2_2_3_3_*Ym_2_2_3_3_ =e= 1 ;
lift_1_.. q_0_1_0_ - ((230.96877737233808 - x_0_1_)*(230.96877737233808 - x_0_1_) + (63.91810281951598 - y_0_1_)*(63.91810281951598 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_2_.. c2t_0_1_0_*q_0_1_0_ - ((230.96877737233808 - x_0_1_)*(230.96877737233808 - x_0_1_) - (63.91810281951598 - y_0_1_)*(63.91810281951598 - y_0_1_)) =e= 0 ;
lift_3_.. s2t_0_1_0_*q_0_1_0_ - 2*(230.96877737233808 - x_0_1_)*(63.91810281951598 - y_0_1_) =e= 0 ;
lift_4_.. ecc_0_1_0_*(q_0_1_0_ + 10000) - 0.5*(q_0_1_0_ + 10000 + 0.99863016069851318*(q_0_1_0_ + (-10000))) =e= 0 ;
lift_5_.. ((-0.99862828166482709)*(230.96877737233808 - x_0_1_)*(230.96877737233808 - x_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + 0.99863016069851318*c2t_0_1_0_))*W_0_1_0_0_ + ((-0.99862828166482709)*(230.96877737233808 - x_0_1_)*(63.91810281951598 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_1_ =e= 1 ;
lift_6_.. ((-0.99862828166482709)*(230.96877737233808 - x_0_1_)*(230.96877737233808 - x_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + 0.99863016069851318*c2t_0_1_0_))*W_0_1_0_1_ + ((-0.99862828166482709)*(230.96877737233808 - x_0_1_)*(63.91810281951598 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_2_ =e= 0 ;
lift_7_.. ((-0.99862828166482709)*(230.96877737233808 - x_0_1_)*(63.91810281951598 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*0.99863016069851318*s2t_0_1_0_)*W_0_1_0_1_ + ((-0.99862828166482709)*(63.91810281951598 - y_0_1_)*(63.91810281951598 - y_0_1_) + (q_0_1_0_ + 10000 + 100)*ecc_0_1_0_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_0_))*W_0_1_0_2_ =e= 1 ;
lift_8_.. q_0_1_1_ - ((856.37322548036138 - x_0_1_)*(856.37322548036138 - x_0_1_) + (104.04806820262611 - y_0_1_)*(104.04806820262611 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_9_.. c2t_0_1_1_*q_0_1_1_ - ((856.37322548036138 - x_0_1_)*(856.37322548036138 - x_0_1_) - (104.04806820262611 - y_0_1_)*(104.04806820262611 - y_0_1_)) =e= 0 ;
lift_10_.. s2t_0_1_1_*q_0_1_1_ - 2*(856.37322548036138 - x_0_1_)*(104.04806820262611 - y_0_1_) =e= 0 ;
lift_11_.. ecc_0_1_1_*(q_0_1_1_ + 10000) - 0.5*(q_0_1_1_ + 10000 + 0.99863016069851318*(q_0_1_1_ + (-10000))) =e= 0 ;
lift_12_.. ((-0.99862828166482709)*(856.37322548036138 - x_0_1_)*(856.37322548036138 - x_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + 0.99863016069851318*c2t_0_1_1_))*W_0_1_1_0_ + ((-0.99862828166482709)*(856.37322548036138 - x_0_1_)*(104.04806820262611 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_1_ =e= 1 ;
lift_13_.. ((-0.99862828166482709)*(856.37322548036138 - x_0_1_)*(856.37322548036138 - x_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + 0.99863016069851318*c2t_0_1_1_))*W_0_1_1_1_ + ((-0.99862828166482709)*(856.37322548036138 - x_0_1_)*(104.04806820262611 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_2_ =e= 0 ;
lift_14_.. ((-0.99862828166482709)*(856.37322548036138 - x_0_1_)*(104.04806820262611 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*0.99863016069851318*s2t_0_1_1_)*W_0_1_1_1_ + ((-0.99862828166482709)*(104.04806820262611 - y_0_1_)*(104.04806820262611 - y_0_1_) + (q_0_1_1_ + 10000 + 100)*ecc_0_1_1_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_1_))*W_0_1_1_2_ =e= 1 ;
lift_15_.. q_0_1_2_ - ((809.5840317781653 - x_0_1_)*(809.5840317781653 - x_0_1_) + (79.3730979136304 - y_0_1_)*(79.3730979136304 - y_0_1_) + 1.0000000000000001e-09) =e= 0 ;
lift_16_.. c2t_0_1_2_*q_0_1_2_ - ((809.5840317781653 - x_0_1_)*(809.5840317781653 - x_0_1_) - (79.3730979136304 - y_0_1_)*(79.3730979136304 - y_0_1_)) =e= 0 ;
lift_17_.. s2t_0_1_2_*q_0_1_2_ - 2*(809.5840317781653 - x_0_1_)*(79.3730979136304 - y_0_1_) =e= 0 ;
lift_18_.. ecc_0_1_2_*(q_0_1_2_ + 10000) - 0.5*(q_0_1_2_ + 10000 + 0.99863016069851318*(q_0_1_2_ + (-10000))) =e= 0 ;
lift_19_.. ((-0.99862828166482709)*(809.5840317781653 - x_0_1_)*(809.5840317781653 - x_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + 0.99863016069851318*c2t_0_1_2_))*W_0_1_2_0_ + ((-0.99862828166482709)*(809.5840317781653 - x_0_1_)*(79.3730979136304 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_1_ =e= 1 ;
lift_20_.. ((-0.99862828166482709)*(809.5840317781653 - x_0_1_)*(809.5840317781653 - x_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + 0.99863016069851318*c2t_0_1_2_))*W_0_1_2_1_ + ((-0.99862828166482709)*(809.5840317781653 - x_0_1_)*(79.3730979136304 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_2_ =e= 0 ;
lift_21_.. ((-0.99862828166482709)*(809.5840317781653 - x_0_1_)*(79.3730979136304 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*0.99863016069851318*s2t_0_1_2_)*W_0_1_2_1_ + ((-0.99862828166482709)*(79.3730979136304 - y_0_1_)*(79.3730979136304 - y_0_1_) + (q_0_1_2_ + 10000 + 100)*ecc_0_1_2_*0.5*(1 + (-0.99863016069851318)*c2t_0_1_2_))*W_0_1_2_2_ =e= 1 ;
lift_22_.. q_0_2_0_ - ((231.2382687624921 - x_0_2_)*(231.2382687624921 - x_0_2_) + (71.06255995024014 - y_0_2_)*(71.06255995024014 - y_0_2_) + 1.0000000000000001e-09) =e= 0 ;
lift_23_.. c2t_0_2_0_*q_0_2_0_ - ((231.2382687624921 - x_0_2_)*(231.2382687624921 - x_0_2_) - (71.06255995024014 - y_0_2_)*(71.06255995024014 - y_0_2_)) =e= 0 ;
lift_24_.. s2t_0_2_0_*q_0_2_0_ - 2*(231.2382687624921 - x_0_2_)*(71.06255995024014 - y_0_2_) =e= 0 ;
lift_25_.. ecc_0_2_0_*(q_0_2_0_ + 10000) - 0.5*(q_0_2_0_ + 10000 + 0.99863016069851318*(q_0_2_0_ + (-10000))) =e= 0 ;
lift_26_.. ((-0.99862828166482709)*(231.2382687624921 - x_0_2_)*(231.2382687624921 - x_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*(1 + 0.99863016069851318*c2t_0_2_0_))*W_0_2_0_0_ + ((-0.99862828166482709)*(231.2382687624921 - x_0_2_)*(71.06255995024014 - y_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*0.99863016069851318*s2t_0_2_0_)*W_0_2_0_1_ =e= 1 ;
lift_27_.. ((-0.99862828166482709)*(231.2382687624921 - x_0_2_)*(231.2382687624921 - x_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*(1 + 0.99863016069851318*c2t_0_2_0_))*W_0_2_0_1_ + ((-0.99862828166482709)*(231.2382687624921 - x_0_2_)*(71.06255995024014 - y_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*0.99863016069851318*s2t_0_2_0_)*W_0_2_0_2_ =e= 0 ;
lift_28_.. ((-0.99862828166482709)*(231.2382687624921 - x_0_2_)*(71.06255995024014 - y_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*0.99863016069851318*s2t_0_2_0_)*W_0_2_0_1_ + ((-0.99862828166482709)*(71.06255995024014 - y_0_2_)*(71.06255995024014 - y_0_2_) + (q_0_2_0_ + 10000 + 100)*ecc_0_2_0_*0.5*(1 + (-0.99863016069851318)*c2t_0_2_0_))*W_0_2_0_2_ =e= 1 ;
lift_29_.. q_0_2_1_ - ((859.56701340500808 - x_0_2_)*(859.56701340500808 - x_0_2_) + (115.57656276507555 - y_0_2_)*(115.57656276507555 - y_0_2_) + 1.0000000000000001e-09) =e= 0 ;
lift_30_.. c2t_0_2_1_*q_0_2_1_ - ((859.56701340500808 - x_0_2_)*(859.56701340500808 - x_0_2_) - (115.57656276507555 - y_0_2_)*(115.57656276507555 - y_0_2_)) =e= 0 ;
lift_31_.. s2t_0_2_1_*q_0_2_1_ - 2*(859.56701340500808 - x_0_2_)*(115.57656276507555 - y_0_2_) =e= 0 ;
lift_32_.. ecc_0_2_1_*(q_0_2_1_ + 10000) - 0.5*(q_0_2_1_ + 10000 + 0.99863016069851318*(q_0_2_1_ + (-10000))) =e= 0 ;
lift_33_.. ((-0.99862828166482709)*(859.56701340500808 - x_0_2_)*(859.56701340500808 - x_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*(1 + 0.99863016069851318*c2t_0_2_1_))*W_0_2_1_0_ + ((-0.99862828166482709)*(859.56701340500808 - x_0_2_)*(115.57656276507555 - y_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*0.99863016069851318*s2t_0_2_1_)*W_0_2_1_1_ =e= 1 ;
lift_34_.. ((-0.99862828166482709)*(859.56701340500808 - x_0_2_)*(859.56701340500808 - x_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*(1 + 0.99863016069851318*c2t_0_2_1_))*W_0_2_1_1_ + ((-0.99862828166482709)*(859.56701340500808 - x_0_2_)*(115.57656276507555 - y_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*0.99863016069851318*s2t_0_2_1_)*W_0_2_1_2_ =e= 0 ;
lift_35_.. ((-0.99862828166482709)*(859.56701340500808 - x_0_2_)*(115.57656276507555 - y_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*0.99863016069851318*s2t_0_2_1_)*W_0_2_1_1_ + ((-0.99862828166482709)*(115.57656276507555 - y_0_2_)*(115.57656276507555 - y_0_2_) + (q_0_2_1_ + 10000 + 100)*ecc_0_2_1_*0.5*(1 + (-0.99863016069851318)*c2t_0_2_1_))*W_0_2_1_2_ =e= 1 ;
lift_36_.. q_0_2_2_ - ((797.117256224065 - x_0_2_)*(797.117256224065 - x_0_2_) + (82.77124978898976 - y_0_2_)*(82.77124978898976 - y_0_2_) + 1.0000000000000001e-09) =e= 0 ;
lift_37_.. c2t_0_2_2_*q_0_2_2_ - ((797.117256224065 - x_0_2_)*(797.117256224065 - x_0_2_) - (82.77124978898976 - y_0_2_)*(82.77124978898976 - y_0_2_)) =e= 0 ;
lift_38_.. s2t_0_2_2_*q_0_2_2_ - 2*(797.117256224065 - x_0_2_)*(82.77124978898976 - y_0_2_) =e= 0 ;
lift_39_.. ecc_0_2_2_*(q_0_2_2_ + 10000) - 0.5*(q_0_2_2_ + 10000 + 0.99863016069851318*(q_0_2_2_ + (-10000))) =e= 0 ;
lift_40_.. ((-0.99862828166482709)*(797.117256224065 - x_0_2_)*(797.117256224065 - x_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*(1 + 0.99863016069851318*c2t_0_2_2_))*W_0_2_2_0_ + ((-0.99862828166482709)*(797.117256224065 - x_0_2_)*(82.77124978898976 - y_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*0.99863016069851318*s2t_0_2_2_)*W_0_2_2_1_ =e= 1 ;
lift_41_.. ((-0.99862828166482709)*(797.117256224065 - x_0_2_)*(797.117256224065 - x_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*(1 + 0.99863016069851318*c2t_0_2_2_))*W_0_2_2_1_ + ((-0.99862828166482709)*(797.117256224065 - x_0_2_)*(82.77124978898976 - y_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*0.99863016069851318*s2t_0_2_2_)*W_0_2_2_2_ =e= 0 ;
lift_42_.. ((-0.99862828166482709)*(797.117256224065 - x_0_2_)*(82.77124978898976 - y_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*0.99863016069851318*s2t_0_2_2_)*W_0_2_2_1_ + ((-0.99862828166482709)*(82.77124978898976 - y_0_2_)*(82.77124978898976 - y_0_2_) + (q_0_2_2_ + 10000 + 100)*ecc_0_2_2_*0.5*(1 + (-0.99863016069851318)*c2t_0_2_2_))*W_0_2_2_2_ =e= 1 ;
c10_14_update_1_.. Sp_0_1_0_0_*(Ym_0_1_0_0_ + counts_0_1_0_*W_0_1_0_0_) + Sp_0_1_0_1_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_0_2_*Ym_0_1_0_2_ + Sp_0_1_0_3_*Ym_0_1_0_3_ =e= 1 ;
c10_14_update_2_.. Sp_0_1_0_0_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_0_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_0_2_*Ym_0_1_1_2_ + Sp_0_1_0_3_*Ym_0_1_1_3_ =e= 0 ;
c10_14_update_3_.. Sp_0_1_0_0_*Ym_0_1_0_2_ + Sp_0_1_0_1_*Ym_0_1_1_2_ + Sp_0_1_0_2_*Ym_0_1_2_2_ + Sp_0_1_0_3_*Ym_0_1_2_3_ =e= 0 ;
c10_14_update_4_.. Sp_0_1_0_0_*Ym_0_1_0_3_ + Sp_0_1_0_1_*Ym_0_1_1_3_ + Sp_0_1_0_2_*Ym_0_1_2_3_ + Sp_0_1_0_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_5_.. Sp_0_1_0_1_*(Ym_0_1_0_1_ + counts_0_1_0_*W_0_1_0_1_) + Sp_0_1_1_1_*(Ym_0_1_1_1_ + counts_0_1_0_*W_0_1_0_2_) + Sp_0_1_1_2_*Ym_0_1_1_2_ + Sp_0_1_1_3_*Ym_0_1_1_3_ =e= 1 ;
c10_14_update_6_.. Sp_0_1_0_1_*Ym_0_1_0_2_ + Sp_0_1_1_1_*Ym_0_1_1_2_ + Sp_0_1_1_2_*Ym_0_1_2_2_ + Sp_0_1_1_3_*Ym_0_1_2_3_ =e= 0 ;
c10_14_update_7_.. Sp_0_1_0_1_*Ym_0_1_0_3_ + Sp_0_1_1_1_*Ym_0_1_1_3_ + Sp_0_1_1_2_*Ym_0_1_2_3_ + Sp_0_1_1_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_8_.. Sp_0_1_0_2_*Ym_0_1_0_2_ + Sp_0_1_1_2_*Ym_0_1_1_2_ + Sp_0_1_2_2_*Ym_0_1_2_2_ + Sp_0_1_2_3_*Ym_0_1_2_3_ =e= 1 ;
c10_14_update_9_.. Sp_0_1_0_2_*Ym_0_1_0_3_ + Sp_0_1_1_2_*Ym_0_1_1_3_ + Sp_0_1_2_2_*Ym_0_1_2_3_ + Sp_0_1_2_3_*Ym_0_1_3_3_ =e= 0 ;
c10_14_update_10_.. Sp_0_1_0_3_*Ym_0_1_0_3_ + Sp_0_1_1_3_*Ym_0_1_1_3_ + Sp_0_1_2_3_*Ym_0_1_2_3_ + Sp_0_1_3_3_*Ym_0_1_3_3_ =e= 1 ;
c10_14_update_11_.. Sp_0_2_0_0_*(Ym_0_2_0_0_ + counts_0_2_0_*W_0_2_0_0_) + Sp_0_2_0_1_*(Ym_0_2_0_1_ + counts_0_2_0_*W_0_2_0_1_) + Sp_0_2_0_2_*Ym_0_2_0_2_ + Sp_0_2_0_3_*Ym_0_2_0_3_ =e= 1 ;
c10_14_update_12_.. Sp_0_2_0_0_*(Ym_0_2_0_1_ + counts_0_2_0_*W_0_2_0_1_) + Sp_0_2_0_1_*(Ym_0_2_1_1_ + counts_0_2_0_*W_0_2_0_2_) + Sp_0_2_0_2_*Ym_0_2_1_2_ + Sp_0_2_0_3_*Ym_0_2_1_3_ =e= 0 ;
c10_14_update_13_.. Sp_0_2_0_0_*Ym_0_2_0_2_ + Sp_0_2_0_1_*Ym_0_2_1_2_ + Sp_0_2_0_2_*Ym_0_2_2_2_ + Sp_0_2_0_3_*Ym_0_2_2_3_ =e= 0 ;
c10_14_update_14_.. Sp_0_2_0_0_*Ym_0_2_0_3_ + Sp_0_2_0_1_*Ym_0_2_1_3_ + Sp_0_2_0_2_*Ym_0_2_2_3_ + Sp_0_2_0_3_*Ym_0_2_3_3_ =e= 0 ;
c10_14_update_15_.. Sp_0_2_0_1_*(Ym_0_2_0_1_ + counts_0_2_0_*W_0_2_0_1_) + Sp_0_2_1_1_*(Ym_0_2_1_1_ + counts_0_2_0_*W_0_2_0_2_) + Sp_0_2_1_2_*Ym_0_2_1_2_ + Sp_0_2_1_3_*Ym_0_2_1_3_ =e= 1 ;
c10_14_update_16_.. Sp_0_2_0_1_*Ym_0_2_0_2_ + Sp_0_2_1_1_*Ym_0_2_1_2_ + Sp_0_2_1_2_*Ym_0_2_2_2_ + Sp_0_2_1_3_*Ym_0_2_2_3_ =e= 0 ;
c10_14_update_17_.. Sp_0_2_0_1_*Ym_0_2_0_3_ + Sp_0_2_1_1_*Ym_0_2_1_3_ + Sp_0_2_1_2_*Ym_0_2_2_3_ + Sp_0_2_1_3_*Ym_0_2_3_3_ =e= 0 ;
c10_14_update_18_.. Sp_0_2_0_2_*Ym_0_2_0_2_ + Sp_0_2_1_2_*Ym_0_2_1_2_ + Sp_0_2_2_2_*Ym_0_2_2_2_ + Sp_0_2_2_3_*Ym_0_2_2_3_ =e= 1 ;
c10_14_update_19_.. Sp_0_2_0_2_*Ym_0_2_0_3_ + Sp_0_2_1_2_*Ym_0_2_1_3_ + Sp_0_2_2_2_*Ym_0_2_2_3_ + Sp_0_2_2_3_*Ym_0_2_3_3_ =e= 0 ;
c10_14_update_20_.. Sp_0_2_0_3_*Ym_0_2_0_3_ + Sp_0_2_1_3_*Ym_0_2_1_3_ + Sp_0_2_2_3_*Ym_0_2_2_3_ + Sp_0_2_3_3_*Ym_0_2_3_3_ =e= 1 ;
c10_14_update_21_.. Sp_1_1_0_0_*(Ym_1_1_0_0_ + counts_0_1_1_*W_0_1_1_0_) + Sp_1_1_0_1_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_0_2_*Ym_1_1_0_2_ + Sp_1_1_0_3_*Ym_1_1_0_3_ =e= 1 ;
c10_14_update_22_.. Sp_1_1_0_0_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_0_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_0_2_*Ym_1_1_1_2_ + Sp_1_1_0_3_*Ym_1_1_1_3_ =e= 0 ;
c10_14_update_23_.. Sp_1_1_0_0_*Ym_1_1_0_2_ + Sp_1_1_0_1_*Ym_1_1_1_2_ + Sp_1_1_0_2_*Ym_1_1_2_2_ + Sp_1_1_0_3_*Ym_1_1_2_3_ =e= 0 ;
c10_14_update_24_.. Sp_1_1_0_0_*Ym_1_1_0_3_ + Sp_1_1_0_1_*Ym_1_1_1_3_ + Sp_1_1_0_2_*Ym_1_1_2_3_ + Sp_1_1_0_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_25_.. Sp_1_1_0_1_*(Ym_1_1_0_1_ + counts_0_1_1_*W_0_1_1_1_) + Sp_1_1_1_1_*(Ym_1_1_1_1_ + counts_0_1_1_*W_0_1_1_2_) + Sp_1_1_1_2_*Ym_1_1_1_2_ + Sp_1_1_1_3_*Ym_1_1_1_3_ =e= 1 ;
c10_14_update_26_.. Sp_1_1_0_1_*Ym_1_1_0_2_ + Sp_1_1_1_1_*Ym_1_1_1_2_ + Sp_1_1_1_2_*Ym_1_1_2_2_ + Sp_1_1_1_3_*Ym_1_1_2_3_ =e= 0 ;
c10_14_update_27_.. Sp_1_1_0_1_*Ym_1_1_0_3_ + Sp_1_1_1_1_*Ym_1_1_1_3_ + Sp_1_1_1_2_*Ym_1_1_2_3_ + Sp_1_1_1_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_28_.. Sp_1_1_0_2_*Ym_1_1_0_2_ + Sp_1_1_1_2_*Ym_1_1_1_2_ + Sp_1_1_2_2_*Ym_1_1_2_2_ + Sp_1_1_2_3_*Ym_1_1_2_3_ =e= 1 ;
c10_14_update_29_.. Sp_1_1_0_2_*Ym_1_1_0_3_ + Sp_1_1_1_2_*Ym_1_1_1_3_ + Sp_1_1_2_2_*Ym_1_1_2_3_ + Sp_1_1_2_3_*Ym_1_1_3_3_ =e= 0 ;
c10_14_update_30_.. Sp_1_1_0_3_*Ym_1_1_0_3_ + Sp_1_1_1_3_*Ym_1_1_1_3_ + Sp_1_1_2_3_*Ym_1_1_2_3_ + Sp_1_1_3_3_*Ym_1_1_3_3_ =e= 1 ;
c10_14_update_31_.. Sp_1_2_0_0_*(Ym_1_2_0_0_ + counts_0_2_1_*W_0_2_1_0_) + Sp_1_2_0_1_*(Ym_1_2_0_1_ + counts_0_2_1_*W_0_2_1_1_) + Sp_1_2_0_2_*Ym_1_2_0_2_ + Sp_1_2_0_3_*Ym_1_2_0_3_ =e= 1 ;
c10_14_update_32_.. Sp_1_2_0_0_*(Ym_1_2_0_1_ + counts_0_2_1_*W_0_2_1_1_) + Sp_1_2_0_1_*(Ym_1_2_1_1_ + counts_0_2_1_*W_0_2_1_2_) + Sp_1_2_0_2_*Ym_1_2_1_2_ + Sp_1_2_0_3_*Ym_1_2_1_3_ =e= 0 ;
c10_14_update_33_.. Sp_1_2_0_0_*Ym_1_2_0_2_ + Sp_1_2_0_1_*Ym_1_2_1_2_ + Sp_1_2_0_2_*Ym_1_2_2_2_ + Sp_1_2_0_3_*Ym_1_2_2_3_ =e= 0 ;
c10_14_update_34_.. Sp_1_2_0_0_*Ym_1_2_0_3_ + Sp_1_2_0_1_*Ym_1_2_1_3_ + Sp_1_2_0_2_*Ym_1_2_2_3_ + Sp_1_2_0_3_*Ym_1_2_3_3_ =e= 0 ;
c10_14_update_35_.. Sp_1_2_0_1_*(Ym_1_2_0_1_ + counts_0_2_1_*W_0_2_1_1_) + Sp_1_2_1_1_*(Ym_1_2_1_1_ + counts_0_2_1_*W_0_2_1_2_) + Sp_1_2_1_2_*Ym_1_2_1_2_ + Sp_1_2_1_3_*Ym_1_2_1_3_ =e= 1 ;
c10_14_update_36_.. Sp_1_2_0_1_*Ym_1_2_0_2_ + Sp_1_2_1_1_*Ym_1_2_1_2_ + Sp_1_2_1_2_*Ym_1_2_2_2_ + Sp_1_2_1_3_*Ym_1_2_2_3_ =e= 0 ;
c10_14_update_37_.. Sp_1_2_0_1_*Ym_1_2_0_3_ + Sp_1_2_1_1_*Ym_1_2_1_3_ + Sp_1_2_1_2_*Ym_1_2_2_3_ + Sp_1_2_1_3_*Ym_1_2_3_3_ =e= 0 ;
c10_14_update_38_.. Sp_1_2_0_2_*Ym_1_2_0_2_ + Sp_1_2_1_2_*Ym_1_2_1_2_ + Sp_1_2_2_2_*Ym_1_2_2_2_ + Sp_1_2_2_3_*Ym_1_2_2_3_ =e= 1 ;
c10_14_update_39_.. Sp_1_2_0_2_*Ym_1_2_0_3_ + Sp_1_2_1_2_*Ym_1_2_1_3_ + Sp_1_2_2_2_*Ym_1_2_2_3_ + Sp_1_2_2_3_*Ym_1_2_3_3_ =e= 0 ;
c10_14_update_40_.. Sp_1_2_0_3_*Ym_1_2_0_3_ + Sp_1_2_1_3_*Ym_1_2_1_3_ + Sp_1_2_2_3_*Ym_1_2_2_3_ + Sp_1_2_3_3_*Ym_1_2_3_3_ =e= 1 ;
c10_14_update_41_.. Sp_2_1_0_0_*(Ym_2_1_0_0_ + counts_0_1_2_*W_0_1_2_0_) + Sp_2_1_0_1_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_0_2_*Ym_2_1_0_2_ + Sp_2_1_0_3_*Ym_2_1_0_3_ =e= 1 ;
c10_14_update_42_.. Sp_2_1_0_0_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_0_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_0_2_*Ym_2_1_1_2_ + Sp_2_1_0_3_*Ym_2_1_1_3_ =e= 0 ;
c10_14_update_43_.. Sp_2_1_0_0_*Ym_2_1_0_2_ + Sp_2_1_0_1_*Ym_2_1_1_2_ + Sp_2_1_0_2_*Ym_2_1_2_2_ + Sp_2_1_0_3_*Ym_2_1_2_3_ =e= 0 ;
c10_14_update_44_.. Sp_2_1_0_0_*Ym_2_1_0_3_ + Sp_2_1_0_1_*Ym_2_1_1_3_ + Sp_2_1_0_2_*Ym_2_1_2_3_ + Sp_2_1_0_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_45_.. Sp_2_1_0_1_*(Ym_2_1_0_1_ + counts_0_1_2_*W_0_1_2_1_) + Sp_2_1_1_1_*(Ym_2_1_1_1_ + counts_0_1_2_*W_0_1_2_2_) + Sp_2_1_1_2_*Ym_2_1_1_2_ + Sp_2_1_1_3_*Ym_2_1_1_3_ =e= 1 ;
c10_14_update_46_.. Sp_2_1_0_1_*Ym_2_1_0_2_ + Sp_2_1_1_1_*Ym_2_1_1_2_ + Sp_2_1_1_2_*Ym_2_1_2_2_ + Sp_2_1_1_3_*Ym_2_1_2_3_ =e= 0 ;
c10_14_update_47_.. Sp_2_1_0_1_*Ym_2_1_0_3_ + Sp_2_1_1_1_*Ym_2_1_1_3_ + Sp_2_1_1_2_*Ym_2_1_2_3_ + Sp_2_1_1_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_48_.. Sp_2_1_0_2_*Ym_2_1_0_2_ + Sp_2_1_1_2_*Ym_2_1_1_2_ + Sp_2_1_2_2_*Ym_2_1_2_2_ + Sp_2_1_2_3_*Ym_2_1_2_3_ =e= 1 ;
c10_14_update_49_.. Sp_2_1_0_2_*Ym_2_1_0_3_ + Sp_2_1_1_2_*Ym_2_1_1_3_ + Sp_2_1_2_2_*Ym_2_1_2_3_ + Sp_2_1_2_3_*Ym_2_1_3_3_ =e= 0 ;
c10_14_update_50_.. Sp_2_1_0_3_*Ym_2_1_0_3_ + Sp_2_1_1_3_*Ym_2_1_1_3_ + Sp_2_1_2_3_*Ym_2_1_2_3_ + Sp_2_1_3_3_*Ym_2_1_3_3_ =e= 1 ;
c10_14_update_51_.. Sp_2_2_0_0_*(Ym_2_2_0_0_ + counts_0_2_2_*W_0_2_2_0_) + Sp_2_2_0_1_*(Ym_2_2_0_1_ + counts_0_2_2_*W_0_2_2_1_) + Sp_2_2_0_2_*Ym_2_2_0_2_ + Sp_2_2_0_3_*Ym_2_2_0_3_ =e= 1 ;
c10_14_update_52_.. Sp_2_2_0_0_*(Ym_2_2_0_1_ + counts_0_2_2_*W_0_2_2_1_) + Sp_2_2_0_1_*(Ym_2_2_1_1_ + counts_0_2_2_*W_0_2_2_2_) + Sp_2_2_0_2_*Ym_2_2_1_2_ + Sp_2_2_0_3_*Ym_2_2_1_3_ =e= 0 ;
c10_14_update_53_.. Sp_2_2_0_0_*Ym_2_2_0_2_ + Sp_2_2_0_1_*Ym_2_2_1_2_ + Sp_2_2_0_2_*Ym_2_2_2_2_ + Sp_2_2_0_3_*Ym_2_2_2_3_ =e= 0 ;
c10_14_update_54_.. Sp_2_2_0_0_*Ym_2_2_0_3_ + Sp_2_2_0_1_*Ym_2_2_1_3_ + Sp_2_2_0_2_*Ym_2_2_2_3_ + Sp_2_2_0_3_*Ym_2_2_3_3_ =e= 0 ;
c10_14_update_55_.. Sp_2_2_0_1_*(Ym_2_2_0_1_ + counts_0_2_2_*W_0_2_2_1_) + Sp_2_2_1_1_*(Ym_2_2_1_1_ + counts_0_2_2_*W_0_2_2_2_) + Sp_2_2_1_2_*Ym_2_2_1_2_ + Sp_2_2_1_3_*Ym_2_2_1_3_ =e= 1 ;
c10_14_update_56_.. Sp_2_2_0_1_*Ym_2_2_0_2_ + Sp_2_2_1_1_*Ym_2_2_1_2_ + Sp_2_2_1_2_*Ym_2_2_2_2_ + Sp_2_2_1_3_*Ym_2_2_2_3_ =e= 0 ;
c10_14_update_57_.. Sp_2_2_0_1_*Ym_2_2_0_3_ + Sp_2_2_1_1_*Ym_2_2_1_3_ + Sp_2_2_1_2_*Ym_2_2_2_3_ + Sp_2_2_1_3_*Ym_2_2_3_3_ =e= 0 ;
c10_14_update_58_.. Sp_2_2_0_2_*Ym_2_2_0_2_ + Sp_2_2_1_2_*Ym_2_2_1_2_ + Sp_2_2_2_2_*Ym_2_2_2_2_ + Sp_2_2_2_3_*Ym_2_2_2_3_ =e= 1 ;
c10_14_update_59_.. Sp_2_2_0_2_*Ym_2_2_0_3_ + Sp_2_2_1_2_*Ym_2_2_1_3_ + Sp_2_2_2_2_*Ym_2_2_2_3_ + Sp_2_2_2_3_*Ym_2_2_3_3_ =e= 0 ;
c10_14_update_60_.. Sp_2_2_0_3_*Ym_2_2_0_3_ + Sp_2_2_1_3_*Ym_2_2_1_3_ + Sp_2_2_2_3_*Ym_2_2_2_3_ + Sp_2_2_3_3_*Ym_2_2_3_3_ =e= 1 ;
obj.. GAMS_OBJECTIVE =e= 3.293666632216898e-06*(Sp_0_1_0_0_*Sp_0_1_1_1_ - power(Sp_0_1_0_1_, 2)) + 3.4235943955993502e-06*(Sp_0_2_0_0_*Sp_0_2_1_1_ - power(Sp_0_2_0_1_, 2)) + 2.8860878945979266e-06*(Sp_1_1_0_0_*Sp_1_1_1_1_ - power(Sp_1_1_0_1_, 2)) + 2.9850916478098295e-06*(Sp_1_2_0_0_*Sp_1_2_1_1_ - power(Sp_1_2_0_1_, 2)) + 3.0669554536589316e-06*(Sp_2_1_0_0_*Sp_2_1_1_1_ - power(Sp_2_1_0_1_, 2)) + 3.2367480374307225e-06*(Sp_2_2_0_0_*Sp_2_2_1_1_ - power(Sp_2_2_0_1_, 2)) ;

Sm_0_1_0_0_.up = 8.190213484179443;
Sm_0_1_1_1_.up = 4.3525510230571856;
Sm_0_1_2_2_.up = 3.8357676387671789;
Sm_0_1_3_3_.up = 2.4732661425131863;
Sm_0_2_0_0_.up = 22.10430857102865;
Sp_0_1_0_0_.up = 8.190213484179443;
Sp_0_1_2_2_.up = 3.8357676387671789;
Sm_0_2_1_1_.up = 12.739939621988876;
Sp_0_1_1_1_.up = 4.3525510230571856;
Sp_0_1_3_3_.up = 2.4732661425131863;
Sm_0_2_2_2_.up = 4.835767638767178;
Sm_0_2_3_3_.up = 3.4732661425131863;
Sm_1_1_0_0_.up = 90.24772855839579;
Sm_1_1_1_1_.up = 198.95479129822743;
Sm_1_1_2_2_.up = 8.411906177025279;
Sm_1_1_3_3_.up = 16.56518648918098;
Sm_1_2_0_0_.up = 144.55041070091292;
Sp_1_1_0_0_.up = 90.24772855839579;
Sp_1_1_2_2_.up = 8.411906177025279;
Sm_1_2_1_1_.up = 310.57595543775403;
Sp_1_1_1_1_.up = 198.95479129822743;
Sp_1_1_3_3_.up = 16.56518648918098;
Sm_1_2_2_2_.up = 9.411906177025279;
Sm_1_2_3_3_.up = 17.56518648918098;
Sm_2_1_0_0_.up = 89.0003642798521;
Sm_2_1_1_1_.up = 186.78437550761154;
Sm_2_1_2_2_.up = 8.344796732068623;
Sm_2_1_3_3_.up = 16.607148460227069;
Sm_2_2_0_0_.up = 142.71251838132099;
Sp_2_1_0_0_.up = 89.0003642798521;
Sp_2_1_2_2_.up = 8.344796732068623;
Sm_2_2_1_1_.up = 294.75066855967867;
Sp_2_1_1_1_.up = 186.78437550761154;
Sp_2_1_3_3_.up = 16.607148460227069;
Sm_2_2_2_2_.up = 9.344796732068623;
Sm_2_2_3_3_.up = 17.607148460227069;
Ym_0_1_0_0_.up = 12.000000000000004;
Ym_0_1_1_1_.up = 12.000000000000004;
Ym_0_1_2_2_.up = 4.0000000000000009;
Ym_0_1_3_3_.up = 4.0000000000000009;
Ym_0_2_0_0_.up = 12.000000000000004;
Ym_0_2_1_1_.up = 12.000000000000004;
Ym_0_2_2_2_.up = 4.0000000000000009;
Ym_0_2_3_3_.up = 4.0000000000000009;
Ym_1_1_0_0_.up = 12.000000000000004;
Ym_1_1_1_1_.up = 12.000000000000004;
Ym_1_1_2_2_.up = 4.0000000000000009;
Ym_1_1_3_3_.up = 4.0000000000000009;
Ym_1_2_0_0_.up = 12.000000000000004;
Ym_1_2_1_1_.up = 12.000000000000004;
Ym_1_2_2_2_.up = 4.0000000000000009;
Ym_1_2_3_3_.up = 4.0000000000000009;
Ym_2_1_0_0_.up = 12.000000000000004;
Ym_2_1_1_1_.up = 12.000000000000004;
Ym_2_1_2_2_.up = 4.0000000000000009;
Ym_2_1_3_3_.up = 4.0000000000000009;
Ym_2_2_0_0_.up = 12.000000000000004;
Ym_2_2_1_1_.up = 12.000000000000004;
Ym_2_2_2_2_.up = 4.0000000000000009;
Ym_2_2_3_3_.up = 4.0000000000000009;
W_0_1_0_0_.up = 1461026301466.4905;
W_0_1_0_2_.up = 1461026301466.4905;
W_0_1_1_0_.up = 0.010323051770292052;
W_0_1_1_2_.up = 0.010323051770292052;
W_0_1_2_0_.up = 0.010381591422045073;
W_0_1_2_2_.up = 0.010381591422045073;
W_0_2_0_0_.up = 1461026301466.4905;
W_0_2_0_2_.up = 1461026301466.4905;
W_0_2_1_0_.up = 0.010365255732849335;
W_0_2_1_2_.up = 0.010365255732849335;
W_0_2_2_0_.up = 0.010464596676222019;
W_0_2_2_2_.up = 0.010464596676222019;
Sp_0_2_0_0_.up = 22.10430857102865;
Sp_0_2_1_1_.up = 12.739939621988876;
Sp_0_2_2_2_.up = 4.835767638767178;
Sp_0_2_3_3_.up = 3.4732661425131863;
Sp_1_2_0_0_.up = 144.55041070091292;
Sp_1_2_1_1_.up = 310.57595543775403;
Sp_1_2_2_2_.up = 9.411906177025279;
Sp_1_2_3_3_.up = 17.56518648918098;
Sp_2_2_0_0_.up = 142.71251838132099;
Sp_2_2_1_1_.up = 294.75066855967867;
Sp_2_2_2_2_.up = 9.344796732068623;
Sp_2_2_3_3_.up = 17.607148460227069;
x_0_0_.lo = 249.85303358623969;
x_0_0_.up = 249.85303358623969;
y_0_0_.lo = 43.6674043450676;
y_0_0_.up = 43.6674043450676;
x_0_1_.lo = 211.85463358623969;
x_0_1_.up = 287.85143358623969;
S_0_0_.lo = 22.352;
S_0_0_.up = 37.998399999999997;
delta_0_0_.lo = -0.5235987755982988;
delta_0_0_.up = 0.5235987755982988;
x_0_2_.lo = 173.85623358623968;
x_0_2_.up = 325.8498335862397;
S_0_1_.lo = 22.352;
S_0_1_.up = 37.998399999999997;
delta_0_1_.lo = -0.5235987755982988;
delta_0_1_.up = 0.5235987755982988;
y_0_1_.lo = 5.6690043450676058;
y_0_1_.up = 81.665804345067599;
y_0_2_.lo = -32.32939565493239;
y_0_2_.up = 119.66420434506759;
Sm_0_1_0_1_.lo = -5.9706215823498638;
Sm_0_1_0_1_.up = 5.9706215823498638;
Sm_0_1_0_2_.lo = -5.6049759889949655;
Sm_0_1_0_2_.up = 5.6049759889949655;
Sm_0_1_0_3_.lo = -4.500730797367909;
Sm_0_1_0_3_.up = 4.500730797367909;
Sm_0_1_1_2_.lo = -4.085997351972432;
Sm_0_1_1_2_.up = 4.085997351972432;
Sm_0_1_1_3_.lo = -3.2810085459944274;
Sm_0_1_1_3_.up = 3.2810085459944274;
Sm_0_1_2_3_.lo = -3.080076984672723;
Sm_0_1_2_3_.up = 3.080076984672723;
Sp_0_1_0_2_.lo = -5.6049759889949655;
Sp_0_1_0_2_.up = 5.6049759889949655;
Sm_0_2_0_1_.lo = -16.78116672286871;
Sm_0_2_0_1_.up = 16.78116672286871;
Sp_0_1_0_1_.lo = -5.9706215823498638;
Sp_0_1_0_1_.up = 5.9706215823498638;
Sp_0_1_0_3_.lo = -4.500730797367909;
Sp_0_1_0_3_.up = 4.500730797367909;
Sp_0_1_1_2_.lo = -4.085997351972432;
Sp_0_1_1_2_.up = 4.085997351972432;
Sp_0_1_2_3_.lo = -3.080076984672723;
Sp_0_1_2_3_.up = 3.080076984672723;
Sm_0_2_0_2_.lo = -10.338824888018189;
Sm_0_2_0_2_.up = 10.338824888018189;
Sm_0_2_0_3_.lo = -8.762085742756564;
Sm_0_2_0_3_.up = 8.762085742756564;
Sp_0_1_1_3_.lo = -3.2810085459944274;
Sp_0_1_1_3_.up = 3.2810085459944274;
Sm_0_2_1_2_.lo = -7.8490373768928867;
Sm_0_2_1_2_.up = 7.8490373768928867;
Sm_0_2_1_3_.lo = -6.6520072870312017;
Sm_0_2_1_3_.up = 6.6520072870312017;
Sm_0_2_2_3_.lo = -4.09828110465729;
Sm_0_2_2_3_.up = 4.09828110465729;
Sm_1_1_0_1_.lo = -133.99708205955349;
Sm_1_1_0_1_.up = 133.99708205955349;
Sm_1_1_0_2_.lo = -27.552775274423269;
Sm_1_1_0_2_.up = 27.552775274423269;
Sm_1_1_0_3_.lo = -38.664847779278929;
Sm_1_1_0_3_.up = 38.664847779278929;
Sm_1_1_1_2_.lo = -40.90952258179426;
Sm_1_1_1_2_.up = 40.90952258179426;
Sm_1_1_1_3_.lo = -57.408389811692324;
Sm_1_1_1_3_.up = 57.408389811692324;
Sm_1_1_2_3_.lo = -11.804439611939111;
Sm_1_1_2_3_.up = 11.804439611939111;
Sp_1_1_0_2_.lo = -27.552775274423269;
Sp_1_1_0_2_.up = 27.552775274423269;
Sm_1_2_0_1_.lo = -211.88176399198628;
Sm_1_2_0_1_.up = 211.88176399198628;
Sp_1_1_0_1_.lo = -133.99708205955349;
Sp_1_1_0_1_.up = 133.99708205955349;
Sp_1_1_0_3_.lo = -38.664847779278929;
Sp_1_1_0_3_.up = 38.664847779278929;
Sp_1_1_1_2_.lo = -40.90952258179426;
Sp_1_1_1_2_.up = 40.90952258179426;
Sp_1_1_2_3_.lo = -11.804439611939111;
Sp_1_1_2_3_.up = 11.804439611939111;
Sm_1_2_0_2_.lo = -36.884887194723305;
Sm_1_2_0_2_.up = 36.884887194723305;
Sm_1_2_0_3_.lo = -50.38903572255811;
Sm_1_2_0_3_.up = 50.38903572255811;
Sp_1_1_1_3_.lo = -57.408389811692324;
Sp_1_1_1_3_.up = 57.408389811692324;
Sm_1_2_1_2_.lo = -54.065809467907954;
Sm_1_2_1_2_.up = 54.065809467907954;
Sm_1_2_1_3_.lo = -73.86016907860225;
Sm_1_2_1_3_.up = 73.86016907860225;
Sm_1_2_2_3_.lo = -12.857755916882365;
Sm_1_2_2_3_.up = 12.857755916882365;
Sm_2_1_0_1_.lo = -128.93361649299268;
Sm_2_1_0_1_.up = 128.93361649299268;
Sm_2_1_0_2_.lo = -27.252338413344035;
Sm_2_1_0_2_.up = 27.252338413344035;
Sm_2_1_0_3_.lo = -38.445315223181538;
Sm_2_1_0_3_.up = 38.445315223181538;
Sm_2_1_1_2_.lo = -39.480091772150118;
Sm_2_1_1_2_.up = 39.480091772150118;
Sm_2_1_1_3_.lo = -55.695204947155958;
Sm_2_1_1_3_.up = 55.695204947155958;
Sm_2_1_2_3_.lo = -11.772139915915089;
Sm_2_1_2_3_.up = 11.772139915915089;
Sp_2_1_0_2_.lo = -27.252338413344035;
Sp_2_1_0_2_.up = 27.252338413344035;
Sm_2_2_0_1_.lo = -205.09658750142526;
Sm_2_2_0_1_.up = 205.09658750142526;
Sp_2_1_0_1_.lo = -128.93361649299268;
Sp_2_1_0_1_.up = 128.93361649299268;
Sp_2_1_0_3_.lo = -38.445315223181538;
Sp_2_1_0_3_.up = 38.445315223181538;
Sp_2_1_1_2_.lo = -39.480091772150118;
Sp_2_1_1_2_.up = 39.480091772150118;
Sp_2_1_2_3_.lo = -11.772139915915089;
Sp_2_1_2_3_.up = 11.772139915915089;
Sm_2_2_0_2_.lo = -36.518755118364204;
Sm_2_2_0_2_.up = 36.518755118364204;
Sm_2_2_0_3_.lo = -50.127442566650089;
Sm_2_2_0_3_.up = 50.127442566650089;
Sp_2_1_1_3_.lo = -55.695204947155958;
Sp_2_1_1_3_.up = 55.695204947155958;
Sm_2_2_1_2_.lo = -52.482235893028864;
Sm_2_2_1_2_.up = 52.482235893028864;
Sm_2_2_1_3_.lo = -72.03970280395002;
Sm_2_2_1_3_.up = 72.03970280395002;
Sm_2_2_2_3_.lo = -12.82712841567344;
Sm_2_2_2_3_.up = 12.82712841567344;
Ym_0_1_0_1_.lo = -12.000000000000004;
Ym_0_1_0_1_.up = 12.000000000000004;
Ym_0_1_0_2_.lo = -6.928203230275511;
Ym_0_1_0_2_.up = 6.928203230275511;
Ym_0_1_0_3_.lo = -6.928203230275511;
Ym_0_1_0_3_.up = 6.928203230275511;
Ym_0_1_1_2_.lo = -6.928203230275511;
Ym_0_1_1_2_.up = 6.928203230275511;
Ym_0_1_1_3_.lo = -6.928203230275511;
Ym_0_1_1_3_.up = 6.928203230275511;
Ym_0_1_2_3_.lo = -4.0000000000000009;
Ym_0_1_2_3_.up = 4.0000000000000009;
Ym_0_2_0_1_.lo = -12.000000000000004;
Ym_0_2_0_1_.up = 12.000000000000004;
Ym_0_2_0_2_.lo = -6.928203230275511;
Ym_0_2_0_2_.up = 6.928203230275511;
Ym_0_2_0_3_.lo = -6.928203230275511;
Ym_0_2_0_3_.up = 6.928203230275511;
Ym_0_2_1_2_.lo = -6.928203230275511;
Ym_0_2_1_2_.up = 6.928203230275511;
Ym_0_2_1_3_.lo = -6.928203230275511;
Ym_0_2_1_3_.up = 6.928203230275511;
Ym_0_2_2_3_.lo = -4.0000000000000009;
Ym_0_2_2_3_.up = 4.0000000000000009;
Ym_1_1_0_1_.lo = -12.000000000000004;
Ym_1_1_0_1_.up = 12.000000000000004;
Ym_1_1_0_2_.lo = -6.928203230275511;
Ym_1_1_0_2_.up = 6.928203230275511;
Ym_1_1_0_3_.lo = -6.928203230275511;
Ym_1_1_0_3_.up = 6.928203230275511;
Ym_1_1_1_2_.lo = -6.928203230275511;
Ym_1_1_1_2_.up = 6.928203230275511;
Ym_1_1_1_3_.lo = -6.928203230275511;
Ym_1_1_1_3_.up = 6.928203230275511;
Ym_1_1_2_3_.lo = -4.0000000000000009;
Ym_1_1_2_3_.up = 4.0000000000000009;
Ym_1_2_0_1_.lo = -12.000000000000004;
Ym_1_2_0_1_.up = 12.000000000000004;
Ym_1_2_0_2_.lo = -6.928203230275511;
Ym_1_2_0_2_.up = 6.928203230275511;
Ym_1_2_0_3_.lo = -6.928203230275511;
Ym_1_2_0_3_.up = 6.928203230275511;
Ym_1_2_1_2_.lo = -6.928203230275511;
Ym_1_2_1_2_.up = 6.928203230275511;
Ym_1_2_1_3_.lo = -6.928203230275511;
Ym_1_2_1_3_.up = 6.928203230275511;
Ym_1_2_2_3_.lo = -4.0000000000000009;
Ym_1_2_2_3_.up = 4.0000000000000009;
Ym_2_1_0_1_.lo = -12.000000000000004;
Ym_2_1_0_1_.up = 12.000000000000004;
Ym_2_1_0_2_.lo = -6.928203230275511;
Ym_2_1_0_2_.up = 6.928203230275511;
Ym_2_1_0_3_.lo = -6.928203230275511;
Ym_2_1_0_3_.up = 6.928203230275511;
Ym_2_1_1_2_.lo = -6.928203230275511;
Ym_2_1_1_2_.up = 6.928203230275511;
Ym_2_1_1_3_.lo = -6.928203230275511;
Ym_2_1_1_3_.up = 6.928203230275511;
Ym_2_1_2_3_.lo = -4.0000000000000009;
Ym_2_1_2_3_.up = 4.0000000000000009;
Ym_2_2_0_1_.lo = -12.000000000000004;
Ym_2_2_0_1_.up = 12.000000000000004;
Ym_2_2_0_2_.lo = -6.928203230275511;
Ym_2_2_0_2_.up = 6.928203230275511;
Ym_2_2_0_3_.lo = -6.928203230275511;
Ym_2_2_0_3_.up = 6.928203230275511;
Ym_2_2_1_2_.lo = -6.928203230275511;
Ym_2_2_1_2_.up = 6.928203230275511;
Ym_2_2_1_3_.lo = -6.928203230275511;
Ym_2_2_1_3_.up = 6.928203230275511;
Ym_2_2_2_3_.lo = -4.0000000000000009;
Ym_2_2_2_3_.up = 4.0000000000000009;
q_0_1_0_.lo = 1.0000000000000001e-09;
q_0_1_0_.up = 6628.594051035904;
c2t_0_1_0_.lo = -1;
c2t_0_1_0_.up = 1;
s2t_0_1_0_.lo = -1;
s2t_0_1_0_.up = 1;
ecc_0_1_0_.lo = 0.0006849196508433297;
ecc_0_1_0_.up = 0.39876511344673188;
W_0_1_0_1_.lo = -1461026301466.4905;
W_0_1_0_1_.up = 1461026301466.4905;
q_0_1_1_.lo = 323717.9935938933;
q_0_1_1_.up = 425082.655502672;
c2t_0_1_1_.lo = -1;
c2t_0_1_1_.up = 1;
s2t_0_1_1_.lo = -1;
s2t_0_1_1_.up = 1;
ecc_0_1_1_.lo = 0.96939070767926616;
ecc_0_1_1_.up = 0.97636242645537186;
W_0_1_1_1_.lo = -0.010323051770292052;
W_0_1_1_1_.up = 0.010323051770292052;
q_0_1_2_.lo = 272204.9040160984;
q_0_1_2_.up = 362712.726871646;
c2t_0_1_2_.lo = -1;
c2t_0_1_2_.up = 1;
s2t_0_1_2_.lo = -1;
s2t_0_1_2_.up = 1;
ecc_0_1_2_.lo = 0.963928375636232;
ecc_0_1_2_.up = 0.97252151821145438;
W_0_1_2_1_.lo = -0.010381591422045073;
W_0_1_2_1_.up = 0.010381591422045073;
q_0_2_0_.lo = 1.0000000000000001e-09;
q_0_2_0_.up = 19641.244682261164;
c2t_0_2_0_.lo = -1;
c2t_0_2_0_.up = 1;
s2t_0_2_0_.lo = -1;
s2t_0_2_0_.up = 1;
ecc_0_2_0_.lo = 0.0006849196508433297;
ecc_0_2_0_.up = 0.6624094708165555;
W_0_2_0_1_.lo = -1461026301466.4905;
W_0_2_0_1_.up = 1461026301466.4905;
q_0_2_1_.lo = 284854.02803370054;
q_0_2_1_.up = 492075.4460958056;
c2t_0_2_1_.lo = -1;
c2t_0_2_1_.up = 1;
s2t_0_2_1_.lo = -1;
s2t_0_2_1_.up = 1;
ecc_0_2_1_.lo = 0.96544645161258646;
ecc_0_2_1_.up = 0.97942503855446317;
W_0_2_1_1_.lo = -0.010365255732849335;
W_0_2_1_1_.up = 0.010365255732849335;
q_0_2_2_.lo = 222092.9836396997;
q_0_2_2_.up = 401702.46092115628;
c2t_0_2_2_.lo = -1;
c2t_0_2_2_.up = 1;
s2t_0_2_2_.lo = -1;
s2t_0_2_2_.up = 1;
ecc_0_2_2_.lo = 0.9562879217924609;
ecc_0_2_2_.up = 0.97505896688167748;
W_0_2_2_1_.lo = -0.010464596676222019;
W_0_2_2_1_.up = 0.010464596676222019;
Sp_0_2_0_1_.lo = -16.78116672286871;
Sp_0_2_0_1_.up = 16.78116672286871;
Sp_0_2_0_2_.lo = -10.338824888018189;
Sp_0_2_0_2_.up = 10.338824888018189;
Sp_0_2_0_3_.lo = -8.762085742756564;
Sp_0_2_0_3_.up = 8.762085742756564;
Sp_0_2_1_2_.lo = -7.8490373768928867;
Sp_0_2_1_2_.up = 7.8490373768928867;
Sp_0_2_1_3_.lo = -6.6520072870312017;
Sp_0_2_1_3_.up = 6.6520072870312017;
Sp_0_2_2_3_.lo = -4.09828110465729;
Sp_0_2_2_3_.up = 4.09828110465729;
Sp_1_2_0_1_.lo = -211.88176399198628;
Sp_1_2_0_1_.up = 211.88176399198628;
Sp_1_2_0_2_.lo = -36.884887194723305;
Sp_1_2_0_2_.up = 36.884887194723305;
Sp_1_2_0_3_.lo = -50.38903572255811;
Sp_1_2_0_3_.up = 50.38903572255811;
Sp_1_2_1_2_.lo = -54.065809467907954;
Sp_1_2_1_2_.up = 54.065809467907954;
Sp_1_2_1_3_.lo = -73.86016907860225;
Sp_1_2_1_3_.up = 73.86016907860225;
Sp_1_2_2_3_.lo = -12.857755916882365;
Sp_1_2_2_3_.up = 12.857755916882365;
Sp_2_2_0_1_.lo = -205.09658750142526;
Sp_2_2_0_1_.up = 205.09658750142526;
Sp_2_2_0_2_.lo = -36.518755118364204;
Sp_2_2_0_2_.up = 36.518755118364204;
Sp_2_2_0_3_.lo = -50.127442566650089;
Sp_2_2_0_3_.up = 50.127442566650089;
Sp_2_2_1_2_.lo = -52.482235893028864;
Sp_2_2_1_2_.up = 52.482235893028864;
Sp_2_2_1_3_.lo = -72.03970280395002;
Sp_2_2_1_3_.up = 72.03970280395002;
Sp_2_2_2_3_.lo = -12.82712841567344;
Sp_2_2_2_3_.up = 12.82712841567344;

MODEL GAMS_MODEL /all/ ;
option solprint=off;
option limrow=0;
option limcol=0;
option solvelink=5;
SOLVE GAMS_MODEL USING minlp minimizing GAMS_OBJECTIVE;
